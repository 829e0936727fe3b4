// The shared command-line parser and --size parsing.
#include "engine/scene/cli_args.hpp"
#include "tests/scene/scene_test_util.hpp"

namespace snell::cli {
namespace {
using snell::scene::test::error_of;
using snell::scene::test::expect_contains;

Parser make() {
  Parser p("snell_render", "Renders a scene to an image.");
  p.flag("out", "FILE", "output image")
      .flag("set", "KEY=VALUE", "override a scene field", true)
      .flag("verbose", "", "log more")
      .positional("scene", "scene JSON file")
      .positional("extra", "optional second file", false);
  return p;
}

TEST(CliSize, ParsesValidSizes) {
  Size s = parse_size("1280x720");
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  s = parse_size("1X1");
  EXPECT_EQ(s.width, 1);
  EXPECT_EQ(s.height, 1);
  s = parse_size("16384x16384");
  EXPECT_EQ(s.width, 16384);
  EXPECT_EQ(s.height, 16384);
}

TEST(CliSize, RejectsMalformedSizes) {
  for (const char* bad : {"12x", "x5", "0x5", "5x0", "16385x10", "10x16385", "99999999999x5", "12x5x3",
                          "-1x5", " 12x5", "12 x5", "", "abc", "1.5x2", "12x+5", "0x0"}) {
    SCOPED_TRACE(bad);
    std::string m = error_of([&] { parse_size(bad); });
    expect_contains(m, {"--size", std::string("'") + bad + "'", "WIDTHxHEIGHT"});
  }
  std::string m = error_of([] { parse_size("7x7", "--grid", 4); });
  expect_contains(m, {"--grid", "1..4"});
}

TEST(CliParser, ParsesFlagsAndPositionals) {
  Args a = make().parse({"--out", "o.exr", "--set", "a=1", "scene.json", "--set=b=2", "--verbose"});
  EXPECT_FALSE(a.help);
  EXPECT_EQ(a.get("out"), "o.exr");
  EXPECT_EQ(a.all("set"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(a.has("verbose"));
  EXPECT_FALSE(a.has("missing"));
  EXPECT_EQ(a.get("missing", "dflt"), "dflt");
  EXPECT_EQ(a.positional("scene"), "scene.json");
  EXPECT_FALSE(a.positional("extra").has_value());

  a = make().parse({"--out=x.png", "s.json", "--", "-dashed"});
  EXPECT_EQ(a.get("out"), "x.png");
  EXPECT_EQ(a.positional("extra"), "-dashed");
  EXPECT_EQ(a.positionals().size(), 2u);

  // A value may look like a flag or a negative number.
  a = make().parse({"--set", "camera.position=[-1,2,3]", "s.json"});
  EXPECT_EQ(a.all("set").at(0), "camera.position=[-1,2,3]");

  const char* argv[] = {"prog", "--verbose", "s.json"};
  a = make().parse(3, argv);
  EXPECT_TRUE(a.has("verbose"));
  EXPECT_EQ(a.positional("scene"), "s.json");
}

TEST(CliParser, RepeatedPositionalTakesTheRest) {
  Parser p("snell-bench-frame", "");
  p.flag("frames", "N", "frames").repeated_positional("scene", "scenes");
  Args a = p.parse({"x.json", "--frames", "3", "y.json", "z.json"});
  EXPECT_EQ(a.positionals(), (std::vector<std::string>{"x.json", "y.json", "z.json"}));
  EXPECT_EQ(a.get("frames"), "3");
  EXPECT_TRUE(p.parse({}).positionals().empty());  // zero is allowed
}

TEST(CliParser, HelpIsGeneratedFromDeclarations) {
  for (const char* h : {"--help", "-h"}) {
    Args a = make().parse({"s.json", h, "--bogus"});  // help wins over later errors
    EXPECT_TRUE(a.help);
  }
  EXPECT_TRUE(make().parse({"--help"}).help);  // no positional needed for help
  std::string u = make().usage();
  expect_contains(u, {"usage: snell_render", "<scene>", "[extra]", "Renders a scene", "--out FILE",
                      "output image", "--set KEY=VALUE", "(repeatable)", "--verbose", "log more",
                      "-h, --help"});
  EXPECT_EQ(u.find("fields:"), std::string::npos);
  Parser p = make();
  p.epilog("fields:\n  camera.fov_y_deg ...");
  expect_contains(p.usage(), {"-h, --help", "fields:\n  camera.fov_y_deg ...\n"});
}

TEST(CliParser, ErrorsNameTheOffendingArgument) {
  std::string m = error_of([] { make().parse({"--bogus", "s.json"}); });
  expect_contains(m, {"snell_render", "unknown option '--bogus'"});
  m = error_of([] { make().parse({"-x", "s.json"}); });
  expect_contains(m, {"'-x'"});
  m = error_of([] { make().parse({"s.json", "--out"}); });
  expect_contains(m, {"'--out'", "needs a value", "FILE"});
  m = error_of([] { make().parse({"--out", "a", "--out", "b", "s.json"}); });
  expect_contains(m, {"'--out'", "more than once"});
  m = error_of([] { make().parse({"--verbose=1", "s.json"}); });
  expect_contains(m, {"'--verbose'", "no value"});
  m = error_of([] { make().parse({}); });
  expect_contains(m, {"missing argument <scene>"});
  m = error_of([] { make().parse({"a", "b", "c"}); });
  expect_contains(m, {"unexpected argument 'c'"});
  // Cases where CLI11 alone would differ: each keeps snell's reading and message.
  m = error_of([] { make().parse({"---out", "x", "s.json"}); });
  expect_contains(m, {"unknown option '---out'"});
  m = error_of([] { make().parse({"-5", "s.json"}); });
  expect_contains(m, {"unknown option '-5'"});
  m = error_of([] { make().parse({"--bogus=3", "s.json"}); });
  expect_contains(m, {"unknown option '--bogus'"});
  m = error_of([] { make().parse({"--out=", "s.json"}); });  // must not swallow s.json
  expect_contains(m, {"'--out'", "needs a value", "FILE"});
  m = error_of([] { make().parse({"--verbose=", "s.json"}); });
  expect_contains(m, {"'--verbose'", "no value"});
  m = error_of([] { make().parse({"s.json", "--", "-d", "-e"}); });
  expect_contains(m, {"unexpected argument '-e'"});
  m = error_of([] { make().parse({"a", "b", "c", "-x"}); });  // the first problem on the line
  expect_contains(m, {"unexpected argument 'c'"});
}

} // namespace
} // namespace snell::cli
