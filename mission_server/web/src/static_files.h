// The page's files: a fixed list of URL paths, each mapped to one file under static_dir.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swima::web::detail {

struct StaticFile {
  std::string url_path;        // "/static/app.js"
  std::filesystem::path file;  // relative to static_dir: "app.js"
};

// "/", "/index.html", "/static/app.js", "/static/style.css", "/static/favicon.png",
// "/static/vendor/uPlot.iife.min.js" and "/static/vendor/uPlot.min.css" (the last two from
// node_modules/uplot/dist, which `npm install` fills).
const std::vector<StaticFile>& StaticFiles();
const StaticFile* FindStaticFile(std::string_view url_path);

// Content-Type by extension: .html .js .mjs .css .json .png .jpg .jpeg .svg .ico .txt; other
// files are application/octet-stream.
std::string ContentTypeForPath(const std::filesystem::path& path);

// A decoded request path the server will look up at all: it starts with "/", holds only
// printable ASCII without "\" and has no "." or ".." segment. Everything else is a 400.
bool IsCleanRequestPath(std::string_view path);

// The whole file, or nullopt when it cannot be read (or is larger than max_bytes).
std::optional<std::string> ReadWholeFile(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace swima::web::detail
