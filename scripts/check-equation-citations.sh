#!/usr/bin/env bash
# Fails (exit 1) when a paper equation is cited without its paper: every
# "Eq. N" / "Eqs. N" in the C++ sources must have "Liu" or "Panozzo" earlier on
# its line ("Liu Eq. 15", "Panozzo Eq. 15", "(Liu et al. 2013, Sec. 4.3, Eq. 9)"),
# since both papers have an Eq. 1-15. Prints file:line: text for each offender.
#
#   scripts/check-equation-citations.sh [DIR...]   (default: core app)
set -uo pipefail
cd "$(dirname "$0")/.."
dirs=("$@")
[ ${#dirs[@]} -gt 0 ] || dirs=(core app)
find "${dirs[@]}" -type f \( -name '*.h' -o -name '*.cpp' \) -print0 | sort -z | xargs -0 perl -e '
  my $bad = 0;
  while (my $line = <>) {
    while ($line =~ /\bEqs?\.\s*\(?\d/g) {
      next if substr($line, 0, $-[0]) =~ /Liu|Panozzo/;
      print "$ARGV:$.: $line";
      $bad++;
      last;
    }
  } continue { close ARGV if eof; }
  print STDERR "$bad line(s) cite an equation without its paper (write Liu Eq. N or Panozzo Eq. N)\n" if $bad;
  exit($bad ? 1 : 0);
'
