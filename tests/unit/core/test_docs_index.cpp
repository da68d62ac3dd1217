// The README's documentation list names every page in docs/, so a new page
// cannot go unlisted.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/paths.hpp"

namespace fs = std::filesystem;

TEST(DocsIndex, ReadmeListsEveryDocsPage) {
  const fs::path root = OACBENCH_SOURCE_DIR;
  const std::string readme = oac::read_text_file(root / "README.md");
  const auto list = readme.find("## Documentation");
  ASSERT_NE(list, std::string::npos) << "README.md has no '## Documentation' section";
  const std::string section = readme.substr(list);
  int pages = 0;
  for (const auto& entry : fs::directory_iterator(root / "docs")) {
    if (entry.path().extension() != ".md") continue;
    ++pages;
    const std::string link = "](docs/" + entry.path().filename().string() + ")";
    EXPECT_NE(section.find(link), std::string::npos)
        << "README.md's documentation list lacks docs/" << entry.path().filename().string();
  }
  EXPECT_GT(pages, 0);
}
