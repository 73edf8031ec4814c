#include "app/viewer/panel_layout.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace voussoir::viewer {

FieldPlacement place_field(float available, float label_width, float spacing, float preferred, float minimum) {
  const float beside = available - label_width - spacing;
  if (beside >= minimum) return {std::min(preferred, beside), false};
  return {std::max(available, 1.0f), true};
}

namespace {
bool inside_character(const std::string& text, size_t at) {
  return at < text.size() && (static_cast<unsigned char>(text[at]) & 0xC0) == 0x80;  // a UTF-8 continuation byte
}

// The text with `kept` of its bytes around "...": the first `head_share` of them, the rest from its end.
std::string keep(const std::string& text, size_t kept, double head_share) {
  size_t head = static_cast<size_t>(kept * head_share), tail_start = text.size() - (kept - head);
  while (head > 0 && inside_character(text, head)) --head;
  while (inside_character(text, tail_start)) ++tail_start;
  return text.substr(0, head) + "..." + text.substr(tail_start);
}

// The longest such text that fits: the widths grow with `kept`, so bisect.
std::string elide(const std::string& text, float max_width, const std::function<float(const std::string&)>& width,
                  double head_share) {
  if (width(text) <= max_width) return text;
  size_t lo = 0, hi = text.size();  // keeping `hi` bytes never fits, keeping `lo` always does
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    if (width(keep(text, mid, head_share)) <= max_width) lo = mid;
    else hi = mid;
  }
  return keep(text, lo, head_share);
}
}  // namespace

std::string elide_left(const std::string& text, float max_width, const std::function<float(const std::string&)>& width) {
  return elide(text, max_width, width, 0.0);
}

std::string elide_middle(const std::string& text, float max_width, const std::function<float(const std::string&)>& width) {
  return elide(text, max_width, width, 0.5);
}

namespace {
std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}
}  // namespace

std::vector<FolderEntry> list_folder(const std::string& folder, const std::vector<std::string>& extensions) {
  namespace fs = std::filesystem;
  std::vector<FolderEntry> folders, files;
  std::error_code error;
  const fs::path root = folder.empty() ? fs::path(".") : fs::path(folder);
  for (fs::directory_iterator it(root, error), end; !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind_error;
    if (it->is_directory(kind_error)) {
      folders.push_back({name, it->path().string(), true});
    } else if (it->is_regular_file(kind_error)) {
      const std::string extension = lower(it->path().extension().string());
      if (std::find(extensions.begin(), extensions.end(), extension) != extensions.end())
        files.push_back({name, it->path().string(), false});
    }
  }
  const auto by_name = [](const FolderEntry& a, const FolderEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  folders.insert(folders.end(), files.begin(), files.end());
  return folders;
}

}  // namespace voussoir::viewer
