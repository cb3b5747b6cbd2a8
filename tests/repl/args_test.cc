#include "repl/args.h"

#include <gtest/gtest.h>

namespace els {
namespace {

using Words = std::vector<std::string>;

TEST(SplitCommandsTest, QuotesSemicolonsAndComments) {
  StatusOr<std::vector<CommandLine>> c = SplitCommands(R"(scene load "my scene.json"; scene show # comment ; not run)");
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->size(), 2u);
  EXPECT_EQ((*c)[0].words, (Words{"scene", "load", "my scene.json"}));
  EXPECT_EQ((*c)[0].text, R"(scene load "my scene.json")");
  EXPECT_EQ((*c)[1].words, (Words{"scene", "show"}));
  EXPECT_EQ((*c)[1].text, "scene show");
  StatusOr<std::vector<CommandLine>> q = SplitCommands(R"(say "a \"b\" ; # c" "")");
  ASSERT_TRUE(q.ok());
  EXPECT_EQ((*q)[0].words, (Words{"say", "a \"b\" ; # c", ""}));
  EXPECT_TRUE(SplitCommands("  ;; # only a comment")->empty());
}

TEST(SplitCommandsTest, UnterminatedQuoteIsAnError) {
  EXPECT_EQ(SplitCommands(R"(scene load "x.json)").status().message(),
            "unterminated quote that opens at column 12");
  EXPECT_TRUE(EndsInsideQuote(R"(parse "a red)"));
  EXPECT_FALSE(EndsInsideQuote(R"(parse "a red" # ")"));
}

const std::vector<FlagSpec> kFlags = {
    {"--objects", "", "N", "count"}, {"--output", "-o", "PREFIX", "where"}, {"--views", "", "AZ,EL ...", "views"},
    {"--fast", "", "", "a switch"}};

TEST(ArgsTest, PositionalsFlagsAliasesAndLists) {
  StatusOr<Args> a = Args::Parse("cmd", {"file", "--objects", "7", "-o", "out", "--views", "0,20", "-90,30", "--fast"}, kFlags);
  ASSERT_TRUE(a.ok()) << a.status().message();
  EXPECT_EQ(a->positional(), Words{"file"});
  EXPECT_EQ(*a->Int("--objects", 6, 1, 20), 7);
  EXPECT_EQ(*a->Text("--output", ""), "out");
  EXPECT_EQ(a->Values("--views"), (Words{"0,20", "-90,30"}));
  EXPECT_TRUE(a->Has("--fast"));
  EXPECT_EQ(*Args::Parse("cmd", {}, kFlags)->Int("--objects", 6, 1, 20), 6);
}

TEST(ArgsTest, ErrorsNameTheFlagAndTheValue) {
  EXPECT_EQ(Args::Parse("cmd", {"--objets", "3"}, kFlags).status().message(),
            "cmd: unknown flag \"--objets\" (did you mean \"--objects\"?)");
  EXPECT_EQ(Args::Parse("cmd", {"--objects"}, kFlags).status().message(), "cmd: --objects needs its value, --objects N: count");
  EXPECT_EQ(Args::Parse("cmd", {"--fast", "x"}, kFlags)->positional(), Words{"x"});  // a switch takes no value
  EXPECT_EQ(Args::Parse("cmd", {"--objects", "1", "--objects", "2"}, kFlags).status().message(),
            "cmd: --objects is given twice");
  EXPECT_EQ(Args::Parse("cmd", {"-x"}, {}).status().message(), "cmd: takes no flags, got \"-x\"");
  StatusOr<Args> many = Args::Parse("cmd", {"--objects", "many"}, kFlags);
  ASSERT_TRUE(many.ok());
  EXPECT_EQ(many->Int("--objects", 6, 1, 20).status().message(),
            "cmd: --objects expects an integer from 1 to 20, got \"many\"");
  StatusOr<Args> two = Args::Parse("cmd", {"--objects", "1", "2"}, kFlags);
  EXPECT_EQ(*two->Int("--objects", 6, 1, 20), 1);
  EXPECT_EQ(two->positional(), Words{"2"});  // a flag takes one value; the rest is positional
  std::vector<FlagSpec> required = {{"--output", "-o", "PREFIX", "where", true}};
  EXPECT_EQ(Args::Parse("render", {}, required).status().message(), "render: needs -o PREFIX");
}

TEST(ArgsTest, SizesPairsAndNumbers) {
  EXPECT_EQ(*ParseSize("320x240", 4096), std::make_pair(320, 240));
  EXPECT_EQ(ParseSize("0x0", 4096).status().message(),
            "WIDTHxHEIGHT with each from 1 to 4096, got \"0x0\"");
  EXPECT_FALSE(ParseSize("320", 4096).ok());
  EXPECT_FALSE(ParseSize("5000x10", 4096).ok());
  EXPECT_EQ(*ParsePair("-30.5,20"), std::make_pair(-30.5, 20.0));
  EXPECT_FALSE(ParsePair("30;20").ok());
  EXPECT_FALSE(ParseNumber("nan").has_value());
  EXPECT_FALSE(ParseInt("12abc").has_value());
}

}  // namespace
}  // namespace els
