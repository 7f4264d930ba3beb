// The validated case-file reader: typed reads, every user error with its
// file:line:col and words, --set overrides, and dump().
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/CaseFile.hpp"
#include "core/CaseSection.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

/// Joins rows into YAML text, one row per line, so that a row's index + 1 is
/// its line number in messages.
std::string lines(std::initializer_list<std::string_view> rows) {
  std::string text;
  for (std::string_view row : rows) {
    text += row;
    text += '\n';
  }
  return text;
}

CaseSection root_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return CaseDocument::parse(text, "case.yaml", overrides).root();
}

/// The message of the InputError that `action` throws; fails the test if it
/// throws nothing.
template <class Action>
std::string input_error(Action&& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

/// Two grids, the first one named `sphere`; rows are numbered for reference.
const std::string k_grids = lines({
    "grids:",                     // 1
    "  - name: sphere",           // 2
    "    generator:",             // 3
    "      type: cubed-sphere",   // 4
    "      radius: 0.5",          // 5
    "      n_radial: 16",         // 6
    "  - name: box",              // 7
    "    generator:",             // 8
    "      type: cartesian",      // 9
    "      cells: [32, 32, 16]",  // 10
});

/// A fresh directory under the system temporary directory, removed at the end.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    m_path = std::filesystem::temp_directory_path() /
             ("oversea-test-case-file-" + std::to_string(::getpid()) + "-" + std::to_string(stamp));
    std::filesystem::create_directories(m_path);
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(m_path, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::filesystem::path& path() const { return m_path; }

 private:
  std::filesystem::path m_path;
};

// --- successful reads -------------------------------------------------------

TEST(CaseSection, ReadsScalarsOfEveryType) {
  const CaseSection root = root_of(lines({"dt: 0.01", "n_steps: 100", "adaptive: true",
                                          "title: \"Tanker over submarine\"", "label: 42"}));
  EXPECT_DOUBLE_EQ(root.required<double>("dt"), 0.01);
  EXPECT_EQ(root.required<int>("n_steps"), 100);
  EXPECT_TRUE(root.required<bool>("adaptive"));
  EXPECT_EQ(root.required<std::string>("title"), "Tanker over submarine");
  EXPECT_EQ(root.required<std::string>("label"), "42");  // a plain number is a fine string
  EXPECT_NO_THROW(root.finish());
}

TEST(CaseSection, ReadsVec3AndLists) {
  const CaseSection root =
      root_of(lines({"origin: [0, -1.5, 2e1]", "extent: [-4, 4.5]", "cells: [32, 16]",
                     "outputs: [history, vtk]", "none: []"}));
  EXPECT_EQ(root.required<Vec3>("origin"), Vec3(0, -1.5, 20));
  EXPECT_EQ(root.required<std::vector<double>>("extent"), (std::vector<double>{-4, 4.5}));
  EXPECT_EQ(root.required<std::vector<int>>("cells"), (std::vector<int>{32, 16}));
  EXPECT_EQ(root.required<std::vector<std::string>>("outputs"),
            (std::vector<std::string>{"history", "vtk"}));
  EXPECT_TRUE(root.required<std::vector<double>>("none").empty());
}

TEST(CaseSection, NumbersAcceptSignsExponentsAndIntegersAsDoubles) {
  const CaseSection root = root_of(lines({"a: +2", "b: -1e-3", "c: 7", "d: -4", "e: .5"}));
  EXPECT_DOUBLE_EQ(root.required<double>("a"), 2.0);
  EXPECT_DOUBLE_EQ(root.required<double>("b"), -1e-3);
  EXPECT_DOUBLE_EQ(root.required<double>("c"), 7.0);
  EXPECT_EQ(root.required<int>("d"), -4);
  EXPECT_DOUBLE_EQ(root.required<double>("e"), 0.5);
}

TEST(CaseSection, BoolsAcceptYamlSpellings) {
  const CaseSection root = root_of(lines({"a: yes", "b: off", "c: False", "d: ON"}));
  EXPECT_TRUE(root.required<bool>("a"));
  EXPECT_FALSE(root.required<bool>("b"));
  EXPECT_FALSE(root.required<bool>("c"));
  EXPECT_TRUE(root.required<bool>("d"));
}

TEST(CaseSection, OptionalGivesFallbackOnlyWhenAbsent) {
  const CaseSection root = root_of(lines({"n_steps: 10"}));
  EXPECT_EQ(root.optional<int>("n_steps", 5), 10);
  EXPECT_EQ(root.optional<int>("n_outer", 5), 5);
  EXPECT_EQ(root.optional<Vec3>("gravity", Vec3(0, 0, -9.81)), Vec3(0, 0, -9.81));
  EXPECT_EQ(root.optional<std::string>("title", "untitled"), "untitled");
  // A fallback is the component's own value: no range check applies to it.
  EXPECT_EQ(root.optional<int>("n_inner", -1, Range::positive()), -1);
}

TEST(CaseSection, SectionsHaveIndexedPathsAndKeepTheFileName) {
  const CaseSection root = root_of(k_grids);
  const std::vector<CaseSection> grids = root.sections("grids");
  ASSERT_EQ(grids.size(), 2u);
  EXPECT_EQ(root.path(), "");
  EXPECT_EQ(grids[0].path(), "grids[0]");
  EXPECT_EQ(grids[1].section("generator").path(), "grids[1].generator");
  EXPECT_EQ(grids[1].file(), "case.yaml");
  EXPECT_EQ(grids[1].section("generator").required<std::vector<int>>("cells"),
            (std::vector<int>{32, 32, 16}));
}

TEST(CaseSection, KeysAreListedInFileOrder) {
  const CaseSection root = root_of(lines({"patches:", "  outlet: {type: outflow}",
                                          "  inlet: {type: inflow}", "  hull: {type: wall}"}));
  const CaseSection patches = root.section("patches");
  EXPECT_EQ(patches.keys(), (std::vector<std::string>{"outlet", "inlet", "hull"}));
  for (const std::string& name : patches.keys()) {
    EXPECT_FALSE(patches.section(name).required<std::string>("type").empty());
  }
  EXPECT_NO_THROW(patches.finish());
}

TEST(CaseSection, OptionalSectionsAreEmptyWhenAbsent) {
  const CaseSection root = root_of(lines({"time: {dt: 0.1}"}));
  EXPECT_FALSE(root.optional_section("turbulence").has_value());
  EXPECT_TRUE(root.optional_sections("bodies").empty());
  ASSERT_TRUE(root.optional_section("time").has_value());
  EXPECT_DOUBLE_EQ(root.optional_section("time")->required<double>("dt"), 0.1);
}

TEST(CaseSection, WhereGivesOneBasedLineAndColumnOfKeyOrSection) {
  const CaseSection root = root_of(k_grids);
  const CaseSection generator = root.sections("grids")[0].section("generator");
  EXPECT_EQ(generator.where("radius"), "case.yaml:5:7");
  EXPECT_EQ(generator.where(), "case.yaml:3:5");  // the `generator:` key
  EXPECT_EQ(generator.where("absent"), "case.yaml:3:5");
  EXPECT_EQ(root.sections("grids")[1].where(), "case.yaml:7:5");
}

TEST(CaseSection, ChoiceAcceptsValidNamesAndFallsBack) {
  const std::vector<std::string> valid = {"cartesian", "cubed-sphere"};
  const CaseSection generator = root_of(k_grids).sections("grids")[0].section("generator");
  EXPECT_EQ(generator.choice("type", valid), "cubed-sphere");
  EXPECT_EQ(generator.choice("stretching", {"uniform", "tanh"}, "uniform"), "uniform");
  EXPECT_THROW(generator.choice("stretching", {"uniform", "tanh"}, "linear"), std::logic_error);
}

TEST(CaseSection, ViewsShareDeclarationsAndOutliveTheDocument) {
  CaseSection time = root_of(lines({"time:", "  dt: 0.1", "  n_steps: 4"})).section("time");
  const CaseSection copy = time;
  EXPECT_DOUBLE_EQ(copy.required<double>("dt"), 0.1);
  EXPECT_TRUE(time.has("n_steps"));  // has() declares the key too
  EXPECT_NO_THROW(time.finish());
  EXPECT_NO_THROW(copy.finish());
}

TEST(CaseSection, RangeOnANonNumberIsAProgrammingError) {
  const CaseSection root = root_of(lines({"title: x"}));
  EXPECT_THROW(root.required<std::string>("title", Range::positive()), std::logic_error);
  EXPECT_THROW(Range::between(2, 1), std::logic_error);
}

// --- unknown keys -------------------------------------------------------------

TEST(CaseSectionErrors, UnknownKeyNamesClosestMatchAndValidKeys) {
  const CaseSection generator =
      root_of(lines({"generator:", "  type: box", "  raduis: 0.5"})).section("generator");
  generator.required<std::string>("type");
  generator.optional<double>("radius", 1.0);
  EXPECT_EQ(input_error([&] { generator.finish(); }),
            "case.yaml:3:3: generator: unknown key 'raduis'; did you mean 'radius'? valid keys: "
            "radius, type");
}

TEST(CaseSectionErrors, UnknownKeyWithoutCloseMatchListsValidKeys) {
  const CaseSection root = root_of(lines({"dt: 0.1", "velocity: 2"}));
  root.required<double>("dt");
  root.has("n_steps");
  EXPECT_EQ(input_error([&] { root.finish(); }),
            "case.yaml:2:1: unknown key 'velocity'; valid keys: dt, n_steps");
}

TEST(CaseSectionErrors, UnknownKeyInSectionThatTakesNone) {
  const CaseSection laminar = root_of(lines({"turbulence:", "  laminar:", "    nu: 1"}))
                                  .section("turbulence")
                                  .section("laminar");
  EXPECT_EQ(input_error([&] { laminar.finish(); }),
            "case.yaml:3:5: turbulence.laminar: unknown key 'nu'; this section takes no keys");
}

// --- wrong types --------------------------------------------------------------

TEST(CaseSectionErrors, NumberGivenText) {
  const CaseSection time = root_of(lines({"time:", "  dt: abc"})).section("time");
  EXPECT_EQ(input_error([&] { time.required<double>("dt"); }),
            "case.yaml:2:7: time.dt: expected a number, got 'abc'");
  const CaseSection units = root_of(lines({"dt: 1.5m"}));
  EXPECT_EQ(input_error([&] { units.required<double>("dt"); }),
            "case.yaml:1:5: dt: expected a number, got '1.5m'");
}

TEST(CaseSectionErrors, NumberMustBeFinite) {
  const CaseSection root = root_of(lines({"a: .inf", "b: nan"}));
  EXPECT_EQ(input_error([&] { root.required<double>("a"); }),
            "case.yaml:1:4: a: expected a number, got '.inf'");
  EXPECT_EQ(input_error([&] { root.required<double>("b"); }),
            "case.yaml:2:4: b: expected a number, got 'nan'");
}

TEST(CaseSectionErrors, IntegerGivenFractionOrHugeValue) {
  const CaseSection root = root_of(lines({"n_steps: 2.5", "n_cells: 99999999999"}));
  EXPECT_EQ(input_error([&] { root.required<int>("n_steps"); }),
            "case.yaml:1:10: n_steps: expected an integer, got '2.5'");
  EXPECT_EQ(input_error([&] { root.optional<int>("n_cells", 1); }),
            "case.yaml:2:10: n_cells: expected an integer, got '99999999999'");
}

TEST(CaseSectionErrors, BoolGivenSentence) {
  const CaseSection root = root_of(lines({"restart: yes please"}));
  EXPECT_EQ(input_error([&] { root.required<bool>("restart"); }),
            "case.yaml:1:10: restart: expected true or false, got 'yes please'");
}

TEST(CaseSectionErrors, StringGivenListOrMapping) {
  const CaseSection root = root_of(lines({"title: [a, b]", "name: {first: x}"}));
  EXPECT_EQ(input_error([&] { root.required<std::string>("title"); }),
            "case.yaml:1:8: title: expected a string, got a list of 2 items");
  EXPECT_EQ(input_error([&] { root.required<std::string>("name"); }),
            "case.yaml:2:7: name: expected a string, got a mapping");
}

TEST(CaseSectionErrors, Vec3OfWrongSizeOrScalar) {
  const CaseSection root = root_of(lines({"a: [1, 2]", "b: [1, 2, 3, 4]", "c: 1"}));
  EXPECT_EQ(input_error([&] { root.required<Vec3>("a"); }),
            "case.yaml:1:4: a: expected a list of 3 numbers, got a list of 2 items");
  EXPECT_EQ(input_error([&] { root.required<Vec3>("b"); }),
            "case.yaml:2:4: b: expected a list of 3 numbers, got a list of 4 items");
  EXPECT_EQ(input_error([&] { root.required<Vec3>("c"); }),
            "case.yaml:3:4: c: expected a list of 3 numbers, got '1'");
}

TEST(CaseSectionErrors, ListElementNamesItsIndexAndColumn) {
  const CaseSection root =
      root_of(lines({"origin: [0, x, 1]", "cells: [4, 4.5]", "names: [a, [b]]"}));
  EXPECT_EQ(input_error([&] { root.required<Vec3>("origin"); }),
            "case.yaml:1:13: origin[1]: expected a number, got 'x'");
  EXPECT_EQ(input_error([&] { root.required<std::vector<int>>("cells"); }),
            "case.yaml:2:12: cells[1]: expected an integer, got '4.5'");
  EXPECT_EQ(input_error([&] { root.required<std::vector<std::string>>("names"); }),
            "case.yaml:3:12: names[1]: expected a string, got a list of 1 item");
}

TEST(CaseSectionErrors, ListGivenScalar) {
  const CaseSection root = root_of(lines({"extent: 4"}));
  EXPECT_EQ(input_error([&] { root.required<std::vector<double>>("extent"); }),
            "case.yaml:1:9: extent: expected a list of numbers, got '4'");
}

TEST(CaseSectionErrors, MappingWhereScalarExpected) {
  const CaseSection root = root_of(lines({"dt:", "  value: 0.1"}));
  EXPECT_EQ(input_error([&] { root.required<double>("dt"); }),
            "case.yaml:2:3: dt: expected a number, got a mapping");
}

TEST(CaseSectionErrors, EmptyValueIsReportedAtItsKey) {
  const CaseSection root = root_of(lines({"time:", "  dt:", "  n_steps: 3"}));
  EXPECT_EQ(input_error([&] { root.section("time").optional<double>("dt", 0.5); }),
            "case.yaml:2:3: time.dt: expected a number, got an empty value");
}

TEST(CaseSectionErrors, ScalarWhereMappingExpected) {
  const CaseSection root = root_of(lines({"time: 3", "solver:"}));
  EXPECT_EQ(input_error([&] { root.section("time"); }),
            "case.yaml:1:7: time: expected a mapping, got '3'");
  EXPECT_EQ(input_error([&] { root.optional_section("solver"); }),
            "case.yaml:2:1: solver: expected a mapping (write 'solver: {}' for an empty one), "
            "got an empty value");
}

TEST(CaseSectionErrors, SectionsNeedAListOfMappings) {
  const CaseSection root = root_of(lines({"grids: {a: 1}", "bodies:", "  - name: hull", "  - 7"}));
  EXPECT_EQ(input_error([&] { root.sections("grids"); }),
            "case.yaml:1:8: grids: expected a list of mappings, got a mapping");
  EXPECT_EQ(input_error([&] { root.optional_sections("bodies"); }),
            "case.yaml:4:5: bodies[1]: expected a mapping, got '7'");
}

// --- ranges -----------------------------------------------------------------

TEST(CaseSectionErrors, OutOfRangePositive) {
  const std::string text = lines({
      "grids:",                    // 1
      "  - name: sphere",          // 2
      "    generator:",            // 3
      "      type: cubed-sphere",  // 4
      "      radius: -0.5",        // 5
  });
  const CaseSection generator = root_of(text).sections("grids")[0].section("generator");
  EXPECT_EQ(input_error([&] { generator.required<double>("radius", Range::positive()); }),
            "case.yaml:5:15: grids[0].generator.radius: value -0.5 is out of range; expected > 0");
}

TEST(CaseSectionErrors, OutOfRangeForEachKind) {
  const CaseSection root = root_of(lines({"a: 0", "b: -1", "c: 1.5", "d: 2", "e: 11"}));
  EXPECT_EQ(input_error([&] { root.required<double>("a", Range::positive()); }),
            "case.yaml:1:4: a: value 0 is out of range; expected > 0");
  EXPECT_EQ(input_error([&] { root.required<int>("b", Range::non_negative()); }),
            "case.yaml:2:4: b: value -1 is out of range; expected >= 0");
  EXPECT_EQ(input_error([&] { root.required<double>("c", Range::at_least(2)); }),
            "case.yaml:3:4: c: value 1.5 is out of range; expected >= 2");
  EXPECT_EQ(input_error([&] { root.required<int>("d", Range::greater_than(2)); }),
            "case.yaml:4:4: d: value 2 is out of range; expected > 2");
  EXPECT_EQ(input_error([&] { root.required<int>("e", Range::between(1, 10)); }),
            "case.yaml:5:4: e: value 11 is out of range; expected >= 1 and <= 10");
}

TEST(CaseSection, RangeBoundsAreInclusiveWhereDocumented) {
  const CaseSection root = root_of(lines({"zero: 0", "one: 1", "tiny: 1e-300"}));
  EXPECT_EQ(root.required<int>("zero", Range::non_negative()), 0);
  EXPECT_EQ(root.required<int>("one", Range::between(0, 1)), 1);
  EXPECT_EQ(root.required<int>("zero", Range::between(0, 1)), 0);
  EXPECT_DOUBLE_EQ(root.required<double>("tiny", Range::positive()), 1e-300);
  EXPECT_TRUE(Range::none().contains(-1e300));
}

TEST(CaseSectionErrors, RangeAppliesToEveryListElement) {
  const CaseSection root = root_of(lines({"cells: [8, 0, 4]", "scale: [1, 2, -3]"}));
  EXPECT_EQ(input_error([&] { root.required<std::vector<int>>("cells", Range::positive()); }),
            "case.yaml:1:12: cells[1]: value 0 is out of range; expected > 0");
  EXPECT_EQ(input_error([&] { root.required<Vec3>("scale", Range::non_negative()); }),
            "case.yaml:2:15: scale[2]: value -3 is out of range; expected >= 0");
}

// --- missing keys and choices -------------------------------------------------

TEST(CaseSectionErrors, MissingRequiredKeyPointsAtTheSection) {
  const CaseSection generator = root_of(k_grids).sections("grids")[1].section("generator");
  EXPECT_EQ(input_error([&] { generator.required<double>("radius"); }),
            "case.yaml:8:5: grids[1].generator: missing required key 'radius'");
  EXPECT_EQ(input_error([&] { generator.section("stretching"); }),
            "case.yaml:8:5: grids[1].generator: missing required key 'stretching'");
}

TEST(CaseSectionErrors, MissingRequiredKeyPointsAtAPresentMisspelling) {
  const CaseSection generator =
      root_of(lines({"generator:", "  type: sphere", "  raduis: 0.5"})).section("generator");
  EXPECT_EQ(input_error([&] { generator.required<double>("radius"); }),
            "case.yaml:3:3: generator: unknown key 'raduis'; did you mean 'radius'? (required key "
            "'radius' is missing)");
  // A present key that is already declared is not a misspelling.
  const CaseSection other = root_of(lines({"g:", "  radiu: 1"})).section("g");
  EXPECT_EQ(other.required<int>("radiu"), 1);
  EXPECT_EQ(input_error([&] { other.required<double>("radius"); }),
            "case.yaml:1:1: g: missing required key 'radius'");
}

TEST(CaseSectionErrors, MissingRequiredKeyAtTheRoot) {
  const CaseSection root = root_of(lines({"# a comment", "time: {dt: 1}"}));
  EXPECT_EQ(input_error([&] { root.sections("grids"); }),
            "case.yaml:2:1: missing required key 'grids'");
}

TEST(CaseSectionErrors, InvalidChoiceNamesClosestAndValid) {
  const CaseSection root = root_of(lines({"generator: cubed-sphre", "scheme: quick"}));
  const std::vector<std::string> generators = {"cartesian", "cubed-sphere"};
  EXPECT_EQ(input_error([&] { root.choice("generator", generators); }),
            "case.yaml:1:12: generator: unknown generator 'cubed-sphre'; did you mean "
            "'cubed-sphere'? valid: cartesian, cubed-sphere");
  EXPECT_EQ(input_error([&] {
              root.choice("scheme", {"upwind", "linear-upwind"}, "upwind");
            }),
            "case.yaml:2:9: scheme: unknown scheme 'quick'; valid: upwind, linear-upwind");
  EXPECT_EQ(input_error([&] { root.choice("convection", generators); }),
            "case.yaml:1:1: missing required key 'convection'");
}

// --- document-level errors ------------------------------------------------------

TEST(CaseDocumentErrors, MalformedYamlGivesLineAndColumn) {
  const std::string text = lines({"time:", "  dt: 0.1", " n_steps: 3"});
  EXPECT_EQ(input_error([&] { CaseDocument::parse(text, "x.yaml"); }),
            "x.yaml:3:2: malformed YAML: end of map not found");
  const std::string unclosed = lines({"a: 1", "b: [1, 2", "c: 3"});
  EXPECT_EQ(input_error([&] { CaseDocument::parse(unclosed, "x.yaml"); }),
            "x.yaml:3:2: malformed YAML: end of sequence flow not found");
}

TEST(CaseDocumentErrors, DuplicateKeyNamesBothLines) {
  const std::string text =
      lines({"grids:", "  - name: a", "    radius: 1", "    n: 2", "    radius: 3"});
  EXPECT_EQ(input_error([&] { CaseDocument::parse(text, "x.yaml"); }),
            "x.yaml:5:5: grids[0]: duplicate key 'radius' (first given at line 3)");
}

TEST(CaseDocumentErrors, RootMustBeOneMapping) {
  EXPECT_EQ(input_error([&] { CaseDocument::parse("- a\n- b\n", "x.yaml"); }),
            "x.yaml:1:1: expected a mapping of keys at the top of the case, got a list");
  EXPECT_EQ(input_error([&] { CaseDocument::parse("# nothing\n", "x.yaml"); }),
            "x.yaml: the case file is empty; expected a mapping of keys");
  EXPECT_EQ(input_error([&] { CaseDocument::parse("a: 1\n---\nb: 2\n", "x.yaml"); }),
            "x.yaml:3:1: the case file holds 2 YAML documents; expected one");
}

TEST(CaseDocumentErrors, NonScalarKeyIsRejected) {
  EXPECT_EQ(input_error([&] { CaseDocument::parse("time:\n  ? [a, b]\n  : 1\n", "x.yaml"); }),
            "x.yaml:2:5: time: a key must be a name, got a list");
}

TEST(CaseDocumentErrors, RecursiveAliasIsRejected) {
  // yaml-cpp builds a cycle here; copying it must stop instead of recursing forever.
  EXPECT_EQ(input_error([&] { CaseDocument::parse("a: &x [*x]\n", "x.yaml"); }),
            "x.yaml:1:4: the case nests too deep or is too large (a recursive alias?)");
}

TEST(CaseDocumentErrors, MissingFileAndDirectoryCannotBeRead) {
  const TemporaryDirectory directory;
  const std::filesystem::path missing = directory.path() / "x.yaml";
  EXPECT_EQ(input_error([&] { CaseDocument::load(missing); }),
            "cannot read case file '" + missing.string() + "': No such file or directory");
  EXPECT_EQ(input_error([&] { CaseDocument::load(directory.path()); }),
            "cannot read case file '" + directory.path().string() + "': Is a directory");
}

TEST(CaseDocument, LoadReadsAFileAndNamesItInMessages) {
  const TemporaryDirectory directory;
  const std::filesystem::path file = directory.path() / "case.yaml";
  std::ofstream(file) << lines({"time:", "  dt: -1"});
  const CaseDocument document = CaseDocument::load(file);
  const CaseSection time = document.root().section("time");
  EXPECT_EQ(input_error([&] { time.required<double>("dt", Range::positive()); }),
            file.string() + ":2:7: time.dt: value -1 is out of range; expected > 0");
}

// --- includes ------------------------------------------------------------------

TEST(CaseIncludes, IncludedKeysAreDefaultsTheCaseAndOverridesWin) {
  const TemporaryDirectory directory;
  std::ofstream(directory.path() / "boat.yaml")
      << lines({"boat:", "  mass: 2.0e6", "  length: 70", "  fins: [1, 2]", "time: {dt: 0.1}"});
  const std::filesystem::path file = directory.path() / "case.yaml";
  std::ofstream(file) << lines({"include: boat.yaml", "boat:", "  length: 60", "  fins: [3]"});
  const CaseDocument document = CaseDocument::load(file, {"boat.mass=1.5e6"});
  const CaseSection boat = document.root().section("boat");
  EXPECT_DOUBLE_EQ(boat.required<double>("length"), 60);   // the case's own value
  EXPECT_DOUBLE_EQ(boat.required<double>("mass"), 1.5e6);  // override of an included key
  EXPECT_EQ(boat.required<std::vector<int>>("fins"), std::vector<int>{3});  // lists whole
  EXPECT_DOUBLE_EQ(document.root().section("time").required<double>("dt"), 0.1);
  EXPECT_FALSE(document.root().has("include"));
  // The effective case holds the merged keys and reads back alike.
  const CaseSection again = CaseDocument::parse(document.dump(), "x.yaml").root();
  EXPECT_DOUBLE_EQ(again.section("time").required<double>("dt"), 0.1);
}

TEST(CaseIncludes, MessagesNameTheIncludedFileAndLine) {
  const TemporaryDirectory directory;
  const std::filesystem::path boat = directory.path() / "boat.yaml";
  std::ofstream(boat) << lines({"boat:", "  mass: -1"});
  const std::filesystem::path file = directory.path() / "case.yaml";
  std::ofstream(file) << lines({"include: [boat.yaml]"});
  const CaseSection b = CaseDocument::load(file).root().section("boat");
  EXPECT_EQ(input_error([&] { b.required<double>("mass", Range::positive()); }),
            boat.string() + ":2:9: boat.mass: value -1 is out of range; expected > 0");
}

TEST(CaseIncludes, MissingFileAndCycleAreErrors) {
  const TemporaryDirectory directory;
  const std::filesystem::path file = directory.path() / "case.yaml";
  std::ofstream(file) << lines({"include: none.yaml"});
  EXPECT_EQ(input_error([&] { CaseDocument::load(file); }),
            file.string() + ":1:1: include: no file '" + (directory.path() / "none.yaml").string() +
                "' (names are relative to the including file)");
  std::ofstream(directory.path() / "a.yaml") << lines({"include: case.yaml"});
  std::ofstream(file) << lines({"include: a.yaml"});
  EXPECT_NE(input_error([&] { CaseDocument::load(file); }).find("includes itself"),
            std::string::npos);
  std::ofstream(file) << lines({"include: {a: 1}"});
  EXPECT_NE(input_error([&] { CaseDocument::load(file); }).find("expected a file name"),
            std::string::npos);
}

// --- overrides -----------------------------------------------------------------

TEST(CaseOverrides, SetsAScalarAndAList) {
  const CaseSection root = root_of(lines({"time:", "  dt: 0.1", "origin: [0, 0, 0]"}),
                                   {"time.dt=2.5e-3", "origin=[0, 0, 1]"});
  EXPECT_DOUBLE_EQ(root.section("time").required<double>("dt"), 2.5e-3);
  EXPECT_EQ(root.required<Vec3>("origin"), Vec3(0, 0, 1));
}

TEST(CaseOverrides, SelectsListElementsByIndexAndByName) {
  const CaseSection root =
      root_of(k_grids, {"grids.1.generator.cells=[8, 8, 8]", "grids.sphere.generator.n_radial=32"});
  const std::vector<CaseSection> grids = root.sections("grids");
  EXPECT_EQ(grids[1].section("generator").required<std::vector<int>>("cells"),
            (std::vector<int>{8, 8, 8}));
  EXPECT_EQ(grids[0].section("generator").required<int>("n_radial"), 32);
  EXPECT_EQ(grids[0].section("generator").required<double>("radius"), 0.5);  // untouched
}

TEST(CaseOverrides, CreatesNewKeysAndMissingMappings) {
  const CaseSection root =
      root_of(lines({"time: {dt: 0.1}", "solver:"}),
              {"time.adaptive=true", "turbulence.model.name=sst", "solver.tolerance=1e-8"});
  EXPECT_TRUE(root.section("time").required<bool>("adaptive"));
  EXPECT_EQ(root.section("turbulence").section("model").required<std::string>("name"), "sst");
  EXPECT_DOUBLE_EQ(root.section("solver").required<double>("tolerance"), 1e-8);
  EXPECT_EQ(root.keys(), (std::vector<std::string>{"time", "solver", "turbulence"}));
}

TEST(CaseOverrides, LaterOverrideWinsAndValueKeepsEquals) {
  const CaseSection root = root_of(lines({"title: a"}), {"title=b", " title = c=d "});
  EXPECT_EQ(root.required<std::string>("title"), "c=d");
}

TEST(CaseOverrides, WhereNamesTheOverride) {
  const CaseSection root = root_of(k_grids, {"grids.0.generator.radius=2",
                                             "grids.box.generator.stretch=tanh", "output.every=5"});
  const std::vector<CaseSection> grids = root.sections("grids");
  const CaseSection sphere = grids[0].section("generator");
  EXPECT_EQ(sphere.where("radius"), "--set grids.0.generator.radius=2");
  EXPECT_EQ(sphere.where("type"), "case.yaml:4:7");  // not overridden
  EXPECT_EQ(grids[1].section("generator").where("stretch"),
            "--set grids.box.generator.stretch=tanh");
  EXPECT_EQ(root.section("output").where(), "--set output.every=5");
}

TEST(CaseOverrides, MisspeltKeyIsCaughtByFinishWithItsOrigin) {
  const CaseSection generator = root_of(k_grids, {"grids.sphere.generator.n_radal=32"})
                                    .sections("grids")[0]
                                    .section("generator");
  generator.choice("type", {"cubed-sphere"});
  generator.required<double>("radius");
  generator.optional<int>("n_radial", 8);
  EXPECT_EQ(input_error([&] { generator.finish(); }),
            "--set grids.sphere.generator.n_radal=32: grids[0].generator: unknown key 'n_radal'; "
            "did you mean 'n_radial'? valid keys: n_radial, radius, type");
}

TEST(CaseOverrides, WrongTypeOfAnOverrideNamesIt) {
  const CaseSection root = root_of(lines({"time: {n_steps: 3}"}), {"time.n_steps=abc"});
  EXPECT_EQ(input_error([&] { root.section("time").required<int>("n_steps"); }),
            "--set time.n_steps=abc: time.n_steps: expected an integer, got 'abc'");
  const CaseSection list = root_of(lines({"origin: [0, 0, 0]"}), {"origin=[0, x, 0]"});
  EXPECT_EQ(input_error([&] { list.required<Vec3>("origin"); }),
            "--set origin=[0, x, 0]: origin[1]: expected a number, got 'x'");
}

TEST(CaseOverrides, RejectsMalformedOverrides) {
  const auto error = [](const std::string& override_text) {
    return input_error([&] { CaseDocument::parse(k_grids, "case.yaml", {override_text}); });
  };
  EXPECT_EQ(error("abc"), "--set 'abc': expected key.path=value");
  EXPECT_EQ(error("=3"), "--set '=3': expected key.path=value");
  EXPECT_EQ(error("grids..n=3"), "--set 'grids..n=3': empty key in 'grids..n'");
  EXPECT_EQ(error("grids.2.generator.n=3"),
            "--set 'grids.2.generator.n=3': index 2 is out of range; 'grids' has 2 elements");
  EXPECT_EQ(error("grids.sphre.generator.n=3"),
            "--set 'grids.sphre.generator.n=3': no element of 'grids' has name 'sphre'; did you "
            "mean 'sphere'? available: sphere, box");
  EXPECT_EQ(error("grids.0.generator.radius.value=3"),
            "--set 'grids.0.generator.radius.value=3': 'grids.0.generator.radius' is a value "
            "('0.5'), not a mapping or a list");
  EXPECT_EQ(error("grids.0.generator.origin=[1, 2"),
            "--set 'grids.0.generator.origin=[1, 2': malformed value: end of sequence flow not "
            "found");
}

TEST(CaseOverrides, NameSelectionNeedsNamedElements) {
  const std::string text = lines({"bodies:", "  - mass: 1", "  - mass: 2", "empty: []"});
  EXPECT_EQ(input_error([&] { CaseDocument::parse(text, "c.yaml", {"bodies.hull.mass=3"}); }),
            "--set 'bodies.hull.mass=3': no element of 'bodies' has a name; use an index from 0 "
            "to 1");
  EXPECT_EQ(input_error([&] { CaseDocument::parse(text, "c.yaml", {"empty.hull.mass=3"}); }),
            "--set 'empty.hull.mass=3': 'empty' is an empty list");
}

// --- dump -------------------------------------------------------------------------

TEST(CaseDocument, DumpWritesTheEffectiveCaseInFileOrder) {
  const std::string text = lines({"title: \"42\"", "time:", "  dt: 0.1", "  mode: yes",
                                  "origin: [0, 0, 0]", "grids:", "  - name: a", "empty:"});
  const CaseDocument document = CaseDocument::parse(text, "case.yaml", {"time.dt=0.2"});
  const std::string dumped = document.dump();
  EXPECT_EQ(dumped,
            "title: \"42\"\ntime:\n  dt: 0.2\n  mode: yes\norigin: [0, 0, 0]\ngrids:\n  - name: "
            "a\nempty: ~\n");
  // Reading the dump back gives the same values, the quoted number still a string.
  const CaseSection again = CaseDocument::parse(dumped, "dumped.yaml").root();
  EXPECT_EQ(again.required<std::string>("title"), "42");
  EXPECT_DOUBLE_EQ(again.section("time").required<double>("dt"), 0.2);
  EXPECT_EQ(again.sections("grids")[0].required<std::string>("name"), "a");
}

}  // namespace
}  // namespace oversea
