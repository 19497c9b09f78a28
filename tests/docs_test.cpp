// The generated reference pages of the documentation site are current: docs/reference/cli.md is
// what `ehstune --help-markdown` prints (the CLI11 definitions of src/cli/) and
// docs/reference/config.md what config_reference_markdown() makes of the field lists. After a
// change to an option or a config key, scripts/gen-docs.sh rewrites both.

#include <gtest/gtest.h>

#include "cli_util.hpp"
#include "ehs/config/config_reference.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kSource = EHS_SOURCE_DIR;

/// The first line where `a` and `b` differ, for the failure message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string l, m;
  for (int n = 1;; ++n) {
    const bool gx = static_cast<bool>(std::getline(x, l)), gy = static_cast<bool>(std::getline(y, m));
    if (!gx && !gy) return "no line differs (line endings?)";
    if (!gx || !gy || l != m)
      return "line " + std::to_string(n) + ":\n  committed: " + (gx ? l : "(end)") + "\n  generated: " + (gy ? m : "(end)");
  }
}

}  // namespace

TEST(Docs, CliReferenceIsCurrent) {
  ehs_test::TempDir t("ehs_docs");
  const ehs_test::Cli r = ehs_test::run_cli({"--help-markdown"}, t.subdir("w"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("## `ehstune tune`"), std::string::npos);
  EXPECT_NE(r.out.find("`--max-evals`"), std::string::npos);
  const std::string committed = ehs_test::slurp(kSource / "docs" / "reference" / "cli.md");
  EXPECT_TRUE(committed == r.out) << "docs/reference/cli.md is stale: run scripts/gen-docs.sh\n"
                                  << first_difference(committed, r.out);
}

TEST(Docs, ConfigReferenceIsCurrent) {
  const std::string generated = ehs::config_reference_markdown();
  EXPECT_NE(generated.find("| `plant.kv` | number | m/V | 3e-6 |"), std::string::npos) << generated;
  const std::string committed = ehs_test::slurp(kSource / "docs" / "reference" / "config.md");
  EXPECT_TRUE(committed == generated) << "docs/reference/config.md is stale: run scripts/gen-docs.sh\n"
                                      << first_difference(committed, generated);
}
