#include "static_files.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

namespace swima::web::detail {

const std::vector<StaticFile>& StaticFiles() {
  static const std::vector<StaticFile> files = {
      {"/", "index.html"},
      {"/index.html", "index.html"},
      {"/static/app.js", "app.js"},
      {"/static/style.css", "style.css"},
      {"/static/favicon.png", "favicon.png"},
      {"/static/vendor/uPlot.iife.min.js", "node_modules/uplot/dist/uPlot.iife.min.js"},
      {"/static/vendor/uPlot.min.css", "node_modules/uplot/dist/uPlot.min.css"},
  };
  return files;
}

const StaticFile* FindStaticFile(std::string_view url_path) {
  const auto& files = StaticFiles();
  const auto it = std::find_if(files.begin(), files.end(),
                               [&](const StaticFile& f) { return f.url_path == url_path; });
  return it == files.end() ? nullptr : &*it;
}

std::string ContentTypeForPath(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".html" || ext == ".htm") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".txt") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

bool IsCleanRequestPath(std::string_view path) {
  if (path.empty() || path.front() != '/') return false;
  for (const char c : path) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= 0x20 || u >= 0x7f || c == '\\') return false;
  }
  // no "." or ".." segment anywhere
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view segment = path.substr(start, end - start);
    if (segment == "." || segment == "..") return false;
    start = end + 1;
  }
  return true;
}

std::optional<std::string> ReadWholeFile(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > max_bytes) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string out(static_cast<std::size_t>(size), '\0');
  in.read(out.data(), static_cast<std::streamsize>(out.size()));
  if (static_cast<std::size_t>(in.gcount()) != out.size()) return std::nullopt;
  return out;
}

}  // namespace swima::web::detail
