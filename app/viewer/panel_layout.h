#pragma once
// Layout arithmetic of the viewer's side panel (GL-free; text widths come
// from the caller, ImGui's CalcTextSize in the window): fields whose labels
// fit beside them or go above them, paths shortened from the left to one
// line, and the entries of a folder for the path dialogs' simple browser.

#include <functional>
#include <string>
#include <vector>

namespace voussoir::viewer {

// A field (input box, slider) followed by its label on one row.
struct FieldPlacement {
  float field_width = 0;
  bool label_above = false;  // the label does not fit beside even the narrowest field: it goes on its own line
};

// available: the row's width; label_width: the label's; spacing: between field
// and label. The field takes `preferred` when the label fits beside it, less
// down to `minimum`, else the whole row with the label above.
FieldPlacement place_field(float available, float label_width, float spacing, float preferred, float minimum);

// `text` unchanged when width(text) <= max_width, else "..." and the longest
// tail that fits (a path keeps its file name).
std::string elide_left(const std::string& text, float max_width, const std::function<float(const std::string&)>& width);

// `text` unchanged when it fits, else its head and tail around "..." (a
// message keeps what it is about and the file it names).
std::string elide_middle(const std::string& text, float max_width, const std::function<float(const std::string&)>& width);

struct FolderEntry {
  std::string name;    // file or folder name
  std::string path;    // folder/name
  bool folder = false;
};

// Sub-folders, then files whose extension (any case) is one of `extensions`
// (".json"), each group sorted by name; hidden entries (".name") left out. An
// unreadable folder lists nothing.
std::vector<FolderEntry> list_folder(const std::string& folder, const std::vector<std::string>& extensions);

}  // namespace voussoir::viewer
