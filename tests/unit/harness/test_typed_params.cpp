// Typed parameters (harness/typed_params.hpp): one visit method is the schema.
// The declarations, the values read for a run and the values written back must
// agree with the struct, and a table or default at fault is a bug found at
// start-up, not a trial that fails later.
#include <gtest/gtest.h>

#include <array>
#include <stdexcept>
#include <string>

#include "harness/typed_params.hpp"

namespace oac::harness {
namespace {

enum class Strategy { ega, random, brim };
constexpr std::array<Choice<Strategy>, 3> kStrategies{{
    {"ega", Strategy::ega}, {"random", Strategy::random}, {"brim", Strategy::brim}}};

struct Shared {
  double L_force = 15.0;
  template <class V>
  void visit(V& v) {
    v("L_force", L_force, {.unit = "N", .meaning = "force limit", .source = "thesis §6.3", .min = 0.1, .max = 300.0});
  }
};

struct Sample {
  Shared shared;
  int attempts = 30;
  bool place = true;
  std::string lens = "43deg";
  Strategy strategy = Strategy::random;
  template <class V>
  void visit(V& v) {
    shared.visit(v);
    v("attempts", attempts, {.meaning = "grasp attempts", .source = "thesis §7.2", .min = 1.0, .max = 1000.0});
    v("place", place, {.meaning = "put objects away", .source = "ours"});
    v("lens", lens, {.meaning = "the lens", .source = "ours"}, {"43deg", "70deg"});
    v("strategy", strategy, {.meaning = "the strategy", .source = "ours"}, kStrategies);
  }
};

const ParamDecl& decl_of(const std::vector<ParamDecl>& decls, const std::string& name) {
  for (const auto& d : decls)
    if (d.name == name) return d;
  throw std::runtime_error("no declaration " + name);
}

TEST(TypedParams, DeclaresEveryFieldWithItsKindDefaultAndMeaningInVisitOrder) {
  const auto decls = declare_params<Sample>();
  ASSERT_EQ(decls.size(), 5u);
  EXPECT_EQ(decls[0].name, "L_force");  // the shared group comes first, where it is visited
  EXPECT_EQ(decls[0].kind, ParamKind::Number);
  EXPECT_EQ(std::get<double>(decls[0].default_value), 15.0);
  EXPECT_EQ(decls[0].unit, "N");
  EXPECT_EQ(decls[0].source, "thesis §6.3");
  EXPECT_EQ(decls[0].min, 0.1);
  EXPECT_EQ(decls[0].max, 300.0);
  EXPECT_EQ(decl_of(decls, "attempts").kind, ParamKind::Integer);
  EXPECT_EQ(std::get<double>(decl_of(decls, "attempts").default_value), 30.0);
  EXPECT_EQ(decl_of(decls, "place").kind, ParamKind::Bool);
  EXPECT_FALSE(decl_of(decls, "place").min.has_value());
  EXPECT_EQ(decl_of(decls, "lens").choices, (std::vector<std::string>{"43deg", "70deg"}));
  const auto& strategy = decl_of(decls, "strategy");
  EXPECT_EQ(strategy.kind, ParamKind::String);
  EXPECT_EQ(std::get<std::string>(strategy.default_value), "random");
  EXPECT_EQ(strategy.choices, (std::vector<std::string>{"ega", "random", "brim"}));
}

TEST(TypedParams, ReadsTheEffectiveValuesIntoTheStruct) {
  Params p = params_of(Sample{});
  p.values["L_force"] = 22.5;
  p.values["attempts"] = 7.0;
  p.values["place"] = false;
  p.values["lens"] = std::string("70deg");
  p.values["strategy"] = std::string("brim");
  const Sample s = read_params<Sample>(p);
  EXPECT_EQ(s.shared.L_force, 22.5);
  EXPECT_EQ(s.attempts, 7);
  EXPECT_FALSE(s.place);
  EXPECT_EQ(s.lens, "70deg");
  EXPECT_EQ(s.strategy, Strategy::brim);
  // ... and writes them back as they were read.
  const Params back = params_of(s);
  EXPECT_EQ(back.values, p.values);
}

TEST(TypedParams, ExperimentRoundTripIsWhatTheSummaryRecords) {
  Experiment e;
  set_params<Sample>(e);
  ASSERT_TRUE(e.typed_params);
  Params given = params_of(Sample{});
  given.values["strategy"] = std::string("ega");
  EXPECT_EQ(e.typed_params(given).values, given.values);
  EXPECT_EQ(e.params.size(), 5u);
}

struct Window {
  int block = 5;
  double near = 0.5, far = 2.0;
  template <class V>
  void visit(V& v) {
    v("block", block, {.source = "ours", .min = 1.0, .max = 21.0});
    v("near", near, {.source = "ours"});
    v("far", far, {.source = "ours"});
  }
  void check(std::vector<ParamProblem>& problems) const {
    if (block % 2 == 0) problems.push_back({"block", "must be odd"});
    if (near >= far) problems.push_back({"near", "must be less than far"});
  }
};

TEST(TypedParams, AStructsOwnCheckBecomesTheExperimentsAndSeesTheReadValues) {
  Experiment e;
  set_params<Window>(e);
  ASSERT_TRUE(e.check_params);
  Params p = params_of(Window{});
  EXPECT_TRUE(e.check_params(p).empty());
  p.values["block"] = 6.0;
  p.values["near"] = 3.0;
  const auto problems = e.check_params(p);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].name, "block");
  EXPECT_EQ(problems[1].name, "near");
  Experiment without;
  set_params<Sample>(without);  // no check method: nothing beyond kinds and ranges
  EXPECT_FALSE(without.check_params);
}

TEST(TypedParams, AValueOfTheWrongKindOrMissingIsABug) {
  Params p = params_of(Sample{});
  p.values["attempts"] = 2.5;  // validate_against refuses this in a file; here it is a bug
  EXPECT_THROW(read_params<Sample>(p), std::logic_error);
  p = params_of(Sample{});
  p.values["place"] = 1.0;
  EXPECT_THROW(read_params<Sample>(p), std::logic_error);
  p = params_of(Sample{});
  p.values["strategy"] = std::string("reflex");
  EXPECT_THROW(read_params<Sample>(p), std::logic_error);
  p = params_of(Sample{});
  p.values.erase("lens");
  EXPECT_THROW(read_params<Sample>(p), std::logic_error);
}

// A count as the libraries keep it (std::size_t), and a pair of flags named
// by one word: the two field types besides the scalars and enums.
struct Flags {
  bool left = false, right = false;
  friend bool operator==(const Flags&, const Flags&) = default;
};
constexpr std::array<Choice<Flags>, 3> kFlagNames{
    {{"none", {false, false}}, {"left", {true, false}}, {"both", {true, true}}}};
struct CountsAndFlags {
  std::size_t points = 200;
  Flags flags{true, false};
  template <class V>
  void visit(V& v) {
    v("points", points, {.meaning = "points sampled", .source = "ours", .min = 1.0, .max = 100000.0});
    v("flags", flags, {.meaning = "which sides", .source = "ours"}, kFlagNames);
  }
};

TEST(TypedParams, ACountIsAnIntegerAndATableMayNameStructValues) {
  const auto decls = declare_params<CountsAndFlags>();
  ASSERT_EQ(decls.size(), 2u);
  EXPECT_EQ(decls[0].kind, ParamKind::Integer);
  EXPECT_EQ(std::get<double>(decls[0].default_value), 200.0);
  EXPECT_EQ(decls[1].kind, ParamKind::String);
  EXPECT_EQ(std::get<std::string>(decls[1].default_value), "left");
  EXPECT_EQ(decls[1].choices, (std::vector<std::string>{"none", "left", "both"}));

  Params p = params_of(CountsAndFlags{});
  p.values["points"] = 4096.0;
  p.values["flags"] = std::string("both");
  const CountsAndFlags read = read_params<CountsAndFlags>(p);
  EXPECT_EQ(read.points, 4096u);
  EXPECT_EQ(read.flags, (Flags{true, true}));
  EXPECT_EQ(params_of(read).values, p.values);

  p.values["points"] = -1.0;  // not a count
  EXPECT_THROW(read_params<CountsAndFlags>(p), std::logic_error);
  p.values["points"] = 2.5;
  EXPECT_THROW(read_params<CountsAndFlags>(p), std::logic_error);
}

struct TwiceDeclared {
  double a = 1, b = 2;
  template <class V>
  void visit(V& v) {
    v("a", a, {.source = "ours"});
    v("a", b, {.source = "ours"});
  }
};
struct DefaultOutOfRange {
  double a = 5;
  template <class V>
  void visit(V& v) {
    v("a", a, {.source = "ours", .min = 0.0, .max = 1.0});
  }
};
struct DefaultNotAChoice {
  std::string a = "c";
  template <class V>
  void visit(V& v) {
    v("a", a, {.source = "ours"}, {"a", "b"});
  }
};
enum class Untabled { one, two };
constexpr std::array<Choice<Untabled>, 1> kOnlyOne{{{"one", Untabled::one}}};
struct DefaultNotInTable {
  Untabled a = Untabled::two;
  template <class V>
  void visit(V& v) {
    v("a", a, {.source = "ours"}, kOnlyOne);
  }
};

TEST(TypedParams, ASchemaAtFaultFailsAtDeclaration) {
  EXPECT_THROW(declare_params<TwiceDeclared>(), std::logic_error);
  EXPECT_THROW(declare_params<DefaultOutOfRange>(), std::logic_error);
  EXPECT_THROW(declare_params<DefaultNotAChoice>(), std::logic_error);
  EXPECT_THROW(declare_params<DefaultNotInTable>(), std::logic_error);
}

}  // namespace
}  // namespace oac::harness
