#include "foothold/core/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"

namespace foothold {
namespace {

// The message of the InputError `f` throws, or "" when it does not throw.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The message of reading `key` of `yaml` (source "s.yaml") into a T.
template <typename T>
std::string readError(const std::string& yaml, const std::string& key) {
  return errorOf([&] {
    YamlSection root = YamlSection::parse(yaml, "s.yaml");
    T value{};
    root.read(key, value);
  });
}

enum class Colour { kRed, kGreen };

Colour parseColour(std::string_view text) {
  if (text == "red") return Colour::kRed;
  if (text == "green") return Colour::kGreen;
  throw InputError("colour '" + std::string(text) + "' is not one of red, green");
}

TEST(YamlReader, ReadsEveryType) {
  YamlSection root = YamlSection::parse(
      "real: 2.5\ncount: -7\nhex: 0x10\nwhole: 20.0\nflag: yes\nname: ragno\n"
      "reals: [1, 2.5]\ncounts: [3, 4]\nnames: [a, b]\nposition: [0.1, 0.2, 0.3]\n"
      "colour: green\nlimit: .inf\n",
      "s.yaml");
  double real = 0.0;
  int count = 0, hex = 0, whole = 0;
  bool flag = false;
  std::string name;
  std::vector<double> reals;
  std::vector<int> counts;
  std::vector<std::string> names;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Colour colour = Colour::kRed;
  double limit = 0.0;
  root.read("real", real);
  root.read("count", count);
  root.read("hex", hex);
  root.read("whole", whole);
  root.read("flag", flag);
  root.read("name", name);
  root.read("reals", reals);
  root.read("counts", counts);
  root.read("names", names);
  root.read("position", position);
  root.readEnum("colour", colour, parseColour);
  root.readNumberOrInfinity("limit", limit);
  EXPECT_NO_THROW(root.finish());
  EXPECT_EQ(real, 2.5);
  EXPECT_EQ(count, -7);
  EXPECT_EQ(hex, 16);
  EXPECT_EQ(whole, 20);
  EXPECT_TRUE(flag);
  EXPECT_EQ(name, "ragno");
  EXPECT_EQ(reals, (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(counts, (std::vector<int>{3, 4}));
  EXPECT_EQ(names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(position, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(colour, Colour::kGreen);
  EXPECT_EQ(limit, std::numeric_limits<double>::infinity());
}

TEST(YamlReader, AbsentKeysKeepTheirDefaults) {
  YamlSection root = YamlSection::parse("other: 1\n", "s.yaml");
  double real = 1.5;
  int count = 3;
  std::string name = "default";
  Eigen::Vector2d size(0.5, 0.4);
  std::optional<double> maybe;
  double angle = 0.25;
  root.read("real", real);
  root.read("count", count);
  root.read("name", name);
  root.read("size", size);
  root.read("maybe", maybe);
  root.readDegrees("angle_deg", angle);
  root.read("other", count);
  EXPECT_EQ(real, 1.5);
  EXPECT_EQ(name, "default");
  EXPECT_EQ(size, Eigen::Vector2d(0.5, 0.4));
  EXPECT_FALSE(maybe.has_value());
  EXPECT_EQ(angle, 0.25);  // exactly: no round trip through degrees
  EXPECT_EQ(count, 1);
}

TEST(YamlReader, OptionalValuesAreSetWhenPresent) {
  YamlSection root = YamlSection::parse("height: 0.05\norigin: [1, 2]\n", "s.yaml");
  std::optional<double> height;
  std::optional<Eigen::Vector2d> origin;
  root.read("height", height);
  root.read("origin", origin);
  ASSERT_TRUE(height.has_value());
  EXPECT_EQ(*height, 0.05);
  ASSERT_TRUE(origin.has_value());
  EXPECT_EQ(*origin, Eigen::Vector2d(1.0, 2.0));
}

TEST(YamlReader, ConvertsDegreesToRadians) {
  YamlSection root = YamlSection::parse("yaw_deg: 90\npitch_deg: -45\n", "s.yaml");
  double yaw = 0.0;
  root.readDegrees("yaw_deg", yaw);
  EXPECT_NEAR(yaw, std::numbers::pi / 2.0, 1e-15);
  EXPECT_NEAR(root.requireDegrees("pitch_deg"), -std::numbers::pi / 4.0, 1e-15);
  EXPECT_EQ(errorOf([] {
              YamlSection section = YamlSection::parse("yaw_deg: .inf\n", "s.yaml");
              double angle = 0.0;
              section.readDegrees("yaw_deg", angle);
            }),
            "s.yaml: yaw_deg: must be a finite number, got '.inf'");
}

TEST(YamlReader, AWrongTypeNamesTheDottedKey) {
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("leg:\n  femur:\n    length: long\n", "r.yaml");
              double length = 0.0;
              root.child("leg").child("femur").read("length", length);
            }),
            "r.yaml: leg.femur.length: must be a number, got 'long'");
  EXPECT_EQ(readError<double>("a: [1]\n", "a"), "s.yaml: a: must be a number, got a list");
  EXPECT_EQ(readError<double>("a:\n", "a"), "s.yaml: a: must be a number, got no value");
  EXPECT_EQ(readError<int>("a: 2.5\n", "a"), "s.yaml: a: must be an integer, got '2.5'");
  EXPECT_EQ(readError<int>("a: 1e12\n", "a"), "s.yaml: a: must be an integer, got '1e12'");
  EXPECT_EQ(readError<bool>("a: maybe\n", "a"), "s.yaml: a: must be true or false, got 'maybe'");
  EXPECT_EQ(readError<std::string>("a: {b: 1}\n", "a"),
            "s.yaml: a: must be a string, got a mapping");
  EXPECT_EQ(readError<std::vector<double>>("a: 1\n", "a"), "s.yaml: a: must be a list, got '1'");
  EXPECT_EQ(readError<std::vector<int>>("a: [1, x]\n", "a"),
            "s.yaml: a[1]: must be an integer, got 'x'");
}

TEST(YamlReader, NonFiniteNumbersAreRefusedUnlessInfinityIsAllowed) {
  EXPECT_EQ(readError<double>("a: .nan\n", "a"), "s.yaml: a: must be a finite number, got '.nan'");
  EXPECT_EQ(readError<double>("a: -.inf\n", "a"),
            "s.yaml: a: must be a finite number, got '-.inf'");
  EXPECT_EQ(readError<Eigen::Vector2d>("a: [1, .nan]\n", "a"),
            "s.yaml: a[1]: must be a finite number, got '.nan'");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("a: .nan\n", "s.yaml");
              double value = 0.0;
              root.readNumberOrInfinity("a", value);
            }),
            "s.yaml: a: must be a number, got '.nan'");
}

TEST(YamlReader, VectorsMustHaveTheirLength) {
  EXPECT_EQ(readError<Eigen::Vector3d>("p: [1, 2]\n", "p"),
            "s.yaml: p: must be a list of 3 numbers, got a list of 2");
  EXPECT_EQ(readError<Eigen::Vector3d>("p: [1, 2, 3, 4]\n", "p"),
            "s.yaml: p: must be a list of 3 numbers, got a list of 4");
  EXPECT_EQ(readError<Eigen::Vector2d>("p: 1\n", "p"),
            "s.yaml: p: must be a list of 2 numbers, got '1'");
  EXPECT_EQ(readError<Eigen::Vector2d>("p: [1, x]\n", "p"),
            "s.yaml: p[1]: must be a number, got 'x'");
  EXPECT_EQ(readError<Eigen::Vector2d>("p: [1, 2]\n", "p"), "");
}

TEST(YamlReader, AnUnknownTopLevelKeyIsNamedWithTheKnownOnes) {
  YamlSection root = YamlSection::parse("rate: 1\nrat: 2\n", "s.yaml");
  double rate = 0.0;
  root.read("rate", rate);
  root.read("range", rate);
  EXPECT_EQ(errorOf([&] { root.finish(); }), "s.yaml: rat: unknown key (known: rate, range)");
}

TEST(YamlReader, AnUnknownNestedKeyIsNamedByItsPath) {
  YamlSection root = YamlSection::parse("projector:\n  optics:\n    colour: red\n", "s.yaml");
  YamlSection projector = root.child("projector");
  (void)projector.child("optics");
  // The document's finish() reaches every section read from it.
  EXPECT_EQ(errorOf([&] { root.finish(); }), "s.yaml: projector.optics.colour: unknown key");
  YamlSection optics = projector.child("optics");
  std::string colour;
  optics.read("colour", colour);
  EXPECT_NO_THROW(root.finish());  // the same section: a second child() shares what it read
}

TEST(YamlReader, AnUnreadSectionIsUnknown) {
  YamlSection root = YamlSection::parse("noise: {sigma: 1}\n", "s.yaml");
  double sigma = 0.0;
  root.read("sigma", sigma);
  EXPECT_EQ(errorOf([&] { root.finish(); }), "s.yaml: noise: unknown key (known: sigma)");
}

TEST(YamlReader, TheDocumentMustBeAMapping) {
  EXPECT_EQ(errorOf([] { (void)YamlSection::parse("[1, 2]\n", "s.yaml"); }),
            "s.yaml: the document must be a mapping, got a list");
  EXPECT_EQ(errorOf([] { (void)YamlSection::parse("just text\n", "s.yaml"); }),
            "s.yaml: the document must be a mapping, got 'just text'");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("noise: 3\n", "s.yaml");
              (void)root.child("noise");
            }),
            "s.yaml: noise: must be a mapping, got '3'");
}

TEST(YamlReader, AnEmptyDocumentIsAnEmptyMapping) {
  for (const char* text : {"", "# only a comment\n", "~\n"}) {
    YamlSection root = YamlSection::parse(text, "s.yaml");
    double rate = 3.0;
    root.read("rate", rate);
    root.child("noise").read("sigma", rate);
    EXPECT_EQ(rate, 3.0) << text;
    EXPECT_NO_THROW(root.finish()) << text;
  }
}

TEST(YamlReader, TextThatIsNotYamlIsAnInputError) {
  const std::string message = errorOf([] { (void)YamlSection::parse("a: [1, 2\n", "s.yaml"); });
  EXPECT_EQ(message.rfind("s.yaml: not valid YAML: ", 0), 0u) << message;
}

TEST(YamlReader, KeysMustBePlainAndUnique) {
  EXPECT_EQ(errorOf([] { (void)YamlSection::parse("? [1, 2]\n: 3\n", "s.yaml"); }),
            "s.yaml: every key must be a plain name");
  EXPECT_EQ(errorOf([] { (void)YamlSection::parse("~: 3\n", "s.yaml"); }),
            "s.yaml: every key must be a plain name");
  EXPECT_EQ(errorOf([] {
              YamlSection root = YamlSection::parse("a:\n  {b: 1}: 2\n", "s.yaml");
              (void)root.child("a");
            }),
            "s.yaml: a: every key must be a plain name");
  EXPECT_EQ(errorOf([] { (void)YamlSection::parse("a: 1\nb: 2\na: 3\n", "s.yaml"); }),
            "s.yaml: a: duplicate key");
}

TEST(YamlReader, RequiredKeysMustBeThere) {
  YamlSection root = YamlSection::parse("trunk: {mass: 1.5, size:}\nname: ragno\n", "r.yaml");
  EXPECT_EQ(root.require<std::string>("name"), "ragno");
  YamlSection trunk = root.requireChild("trunk");
  EXPECT_EQ(trunk.require<double>("mass"), 1.5);
  EXPECT_EQ(errorOf([&] { (void)trunk.require<Eigen::Vector3d>("size"); }),
            "r.yaml: trunk.size: missing required key");
  EXPECT_EQ(errorOf([&] { (void)trunk.require<int>("count"); }),
            "r.yaml: trunk.count: missing required key");
  EXPECT_EQ(errorOf([&] { (void)root.requireChild("leg"); }), "r.yaml: leg: missing required key");
  EXPECT_EQ(errorOf([&] { (void)root.requireDegrees("yaw_deg"); }),
            "r.yaml: yaw_deg: missing required key");
}

TEST(YamlReader, AnEnumParseErrorIsNamedByTheKey) {
  YamlSection root = YamlSection::parse("colour: blue\n", "s.yaml");
  Colour colour = Colour::kRed;
  EXPECT_EQ(errorOf([&] { root.readEnum("colour", colour, parseColour); }),
            "s.yaml: colour: colour 'blue' is not one of red, green");
}

TEST(YamlReader, WithSourceNamesTheSourceOfAValidationError) {
  YamlSection root = YamlSection::parse("a: 1\n", "s.yaml");
  EXPECT_EQ(errorOf([&] { root.withSource([] { throw InputError("a must be even"); }); }),
            "s.yaml: a must be even");
  EXPECT_EQ(root.withSource([] { return 4; }), 4);
  YamlSection nested = root.child("b");
  EXPECT_EQ(errorOf([&] { nested.fail("is wrong"); }), "s.yaml: b: is wrong");
}

}  // namespace
}  // namespace foothold
