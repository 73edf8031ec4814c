# equation_citations: every "Eq. N" in core/ and app/ names its paper (Liu or
# Panozzo; scripts/check-equation-citations.sh). A grep, well under a second.
add_test(NAME equation_citations COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-equation-citations.sh)
