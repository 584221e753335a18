#include "static_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "swima/web/ui_server.h"

namespace swima::web::detail {
namespace {

TEST(StaticFiles, ContentTypeByExtension) {
  EXPECT_EQ(ContentTypeForPath("index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(ContentTypeForPath("a/app.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(ContentTypeForPath("style.CSS"), "text/css; charset=utf-8");
  EXPECT_EQ(ContentTypeForPath("state.json"), "application/json");
  EXPECT_EQ(ContentTypeForPath("favicon.png"), "image/png");
  EXPECT_EQ(ContentTypeForPath("frame.jpg"), "image/jpeg");
  EXPECT_EQ(ContentTypeForPath("Makefile"), "application/octet-stream");
}

TEST(StaticFiles, CleanPaths) {
  for (const char* path : {"/", "/index.html", "/static/vendor/uPlot.min.css", "/a.b/c..d",
                           "//double", "/.hidden-not-a-dot-segment"}) {
    EXPECT_TRUE(IsCleanRequestPath(path)) << path;
  }
  for (const char* path :
       {"", "index.html", "/..", "/../etc/passwd", "/static/../../x", "/static/./app.js", "/a/.",
        "/a\\b", "/a b", "/a\tb", "http://host/x", "/caf\xc3\xa9"}) {
    EXPECT_FALSE(IsCleanRequestPath(path)) << path;
  }
  EXPECT_FALSE(IsCleanRequestPath(std::string("/a\0b", 4)));
}

TEST(StaticFiles, FixedListStaysInsideTheStaticDir) {
  ASSERT_FALSE(StaticFiles().empty());
  for (const StaticFile& f : StaticFiles()) {
    EXPECT_TRUE(IsCleanRequestPath(f.url_path)) << f.url_path;
    EXPECT_TRUE(f.file.is_relative()) << f.file;
    for (const auto& part : f.file) EXPECT_NE(part, "..") << f.file;
    EXPECT_EQ(FindStaticFile(f.url_path), &f);
  }
  EXPECT_EQ(FindStaticFile("/static/package.json"), nullptr);
  EXPECT_EQ(FindStaticFile("/static/"), nullptr);
}

TEST(StaticFiles, TheSourceTreePageHasEveryListedFile) {
  // the repository's web_ui_static/ (node_modules after the build's npm install)
  const std::filesystem::path dir = DefaultStaticDir();
  for (const StaticFile& f : StaticFiles()) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / f.file)) << dir / f.file;
  }
}

}  // namespace
}  // namespace swima::web::detail
