// Unit tests for the schema-driven case-file parser (src/cobeam/core/case_schema.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cobeam/core/error.hpp"
#include "cobeam/core/case_schema.hpp"

namespace cfg = cobeam::config;

namespace {

::testing::AssertionResult contains(const char* text_expr, const char* /*part_expr*/,
                                    const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << text_expr << " does not contain\n  " << part << "\nIt is:\n"
         << text;
}
#define EXPECT_CONTAINS(text, part) EXPECT_PRED_FORMAT2(contains, text, part)

// A schema that exercises every kind; it mimics the shape of cobeam's keys but is not them.
const cfg::Schema& schema() {
  static const cfg::Schema s = [] {
    cfg::Schema t;
    t.add(cfg::string("title", "A name for the run").optional());
    t.add(cfg::real_or_auto("dynamics.dt", "s", "Time step").default_value("auto").positive());
    t.add(cfg::real("dynamics.safety_factor", "", "Fraction of the critical time step")
              .default_value(0.5)
              .range_open_closed(0.0, 1.0));
    t.add(cfg::integer("dynamics.steps", "", "Number of steps").required().min(1));
    t.add(cfg::boolean("dynamics.gravity", "Whether gravity acts").default_value(true));
    t.add(cfg::choice("damping.kind", {"none", "local", "viscous"}, "Damping model")
              .default_value("local"));
    t.add(cfg::real("damping.coefficient", "", "Damping coefficient")
              .default_value(0.7)
              .range(0.0, 1.0));
    t.add(cfg::real_array("domain.size", "m", "Edge lengths of the box")
              .required()
              .length(3)
              .positive());
    t.add(cfg::real_array("domain.origin", "m", "Lower corner of the box")
              .default_value({0.0, 0.0, 0.0})
              .length(3));
    t.add(cfg::real_table("loading.curve", "Pa", "Pairs of time and stress")
              .optional()
              .row_length(2)
              .min_length(2));
    t.add(cfg::table("materials", "Materials, each named by the user").required().non_empty());
    t.add(cfg::real("materials.*.density", "kg/m^3", "Mass density").required().positive());
    t.add(cfg::real("materials.*.poisson", "", "Poisson ratio")
              .default_value(0.25)
              .range_open(-1.0, 0.5));
    t.add(cfg::table("phases.inclusions", "Inclusion phases, one table each"));
    t.add(cfg::real("phases.inclusions.[].radius", "m", "Inclusion radius").required().positive());
    t.add(cfg::string("phases.inclusions.[].material", "Name of a [materials] entry").required());
    t.add(cfg::integer("phases.inclusions.[].seed", "", "Random seed").default_value(7));
    return t;
  }();
  return s;
}

// A valid case; the line numbers matter to the tests below.
constexpr const char* kValid =
    "title = \"demo\"\n"     // 1
    "[dynamics]\n"           // 2
    "steps = 100\n"          // 3
    "[domain]\n"             // 4
    "size = [1, 2, 3e-1]\n"  // 5
    "[materials.silica]\n"   // 6
    "density = 2200\n";      // 7

cfg::Config parse(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return cfg::parse_case_string(text, "case.toml", schema(), overrides);
}

// The UserError message of a case that must fail.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse(text, overrides);
  } catch (const cobeam::UserError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a cobeam::UserError for:\n" << text;
  return {};
}

std::size_t line_count(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')) + 1;
}

}  // namespace

TEST(CaseSchema, ValidCaseAppliesDefaults) {
  const cfg::Config c = parse(kValid);
  EXPECT_EQ(c.file(), "case.toml");
  EXPECT_EQ(c.string("title"), "demo");
  EXPECT_EQ(c.integer("dynamics.steps"), 100);
  EXPECT_DOUBLE_EQ(c.real("dynamics.safety_factor"), 0.5);
  EXPECT_TRUE(c.boolean("dynamics.gravity"));
  EXPECT_EQ(c.string("damping.kind"), "local");
  EXPECT_EQ(c.reals("domain.size"), (std::vector<double>{1.0, 2.0, 0.3}));
  EXPECT_EQ(c.reals("domain.origin"), (std::vector<double>{0.0, 0.0, 0.0}));
  EXPECT_TRUE(c.has("dynamics.safety_factor"));
  EXPECT_FALSE(c.has("loading.curve"));
  EXPECT_EQ(c.where("dynamics.safety_factor").to_string(), "default");
  EXPECT_EQ(c.where("dynamics.steps").to_string(), "case.toml:3:1");

  const nlohmann::json& r = c.resolved();
  EXPECT_EQ(r["title"], "demo");
  EXPECT_EQ(r["dynamics"]["steps"], 100);
  EXPECT_EQ(r["dynamics"]["safety_factor"], 0.5);
  EXPECT_EQ(r["dynamics"]["dt"], "auto");
  EXPECT_EQ(r["dynamics"]["gravity"], true);
  EXPECT_EQ(r["damping"]["kind"], "local");  // a section absent from the file, filled by defaults
  EXPECT_EQ(r["damping"]["coefficient"], 0.7);
  EXPECT_EQ(r["domain"]["origin"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(r["materials"]["silica"]["poisson"], 0.25);
  EXPECT_FALSE(r.contains("loading"));  // optional without default: not invented
  EXPECT_FALSE(r.contains("phases"));   // no inclusions: nothing to resolve
}

TEST(CaseSchema, IntegerIsAcceptedAsReal) {
  const cfg::Config c = parse(kValid);
  EXPECT_DOUBLE_EQ(c.real("materials.silica.density"), 2200.0);
  EXPECT_TRUE(c.resolved()["materials"]["silica"]["density"].is_number_float());
  EXPECT_EQ(c.where("materials.silica.density").to_string(), "case.toml:7:1");
}

TEST(CaseSchema, RealWhereIntegerExpectedIsAnError) {
  const std::string msg = error_of(
      "[dynamics]\n"
      "steps = 100.0\n"
      "[domain]\nsize = [1, 1, 1]\n[materials.a]\ndensity = 1\n");
  EXPECT_CONTAINS(msg,
                  "case.toml:2:1: dynamics.steps: expected an integer >= 1, found number 100.0");
  EXPECT_CONTAINS(msg, "without a decimal point");
}

TEST(CaseSchema, SyntaxErrorReportsLineAndColumn) {
  const std::string msg = error_of(
      "[dynamics]\n"
      "steps = 100\n"
      "safety_factor = = 0.5\n");
  EXPECT_CONTAINS(msg, "invalid case file 'case.toml' (1 problem):");
  EXPECT_CONTAINS(msg, "case.toml:3:");
  EXPECT_CONTAINS(msg, "TOML syntax error");
}

TEST(CaseSchema, UnknownKeySuggestsNearMiss) {
  const std::string msg = error_of(std::string(kValid) +
                                   "[damping]\n"           // 8
                                   "coeficient = 0.5\n"    // 9
                                   "[dynamcs]\n"           // 10
                                   "dt = 1e-6\n"           // 11
                                   "[materials.glass]\n"   // 12
                                   "densty = 2500\n"       // 13
                                   "colour = \"green\"\n"  // 14
  );
  EXPECT_CONTAINS(msg,
                  "case.toml:9:1: damping.coeficient: unknown key; did you mean 'coefficient'?");
  EXPECT_CONTAINS(msg, "case.toml:10:2: dynamcs: unknown table; did you mean 'dynamics'?");
  EXPECT_CONTAINS(msg,
                  "case.toml:13:1: materials.glass.densty: unknown key; did you mean 'density'?");
  // No near miss: the known keys of the table are listed instead.
  EXPECT_CONTAINS(
      msg,
      "case.toml:14:1: materials.glass.colour: unknown key; known keys here: density, poisson");
  // The misspelt density also leaves the required one missing.
  EXPECT_CONTAINS(msg, "case.toml:12:12: materials.glass.density: missing required key");
}

TEST(CaseSchema, UnknownKeyInWrongSectionPointsToIt) {
  const std::string msg = error_of(std::string(kValid) + "[damping]\nsteps = 3\n");
  EXPECT_CONTAINS(msg, "case.toml:9:1: damping.steps: unknown key; did you mean 'dynamics.steps'?");
}

TEST(CaseSchema, WrongTypeNamesExpectedAndFound) {
  const std::string msg = error_of(
      "title = 3\n"         // 1
      "[dynamics]\n"        // 2
      "steps = \"many\"\n"  // 3
      "gravity = 1\n"       // 4
      "[domain]\n"          // 5
      "size = \"big\"\n"    // 6
      "[materials]\n"       // 7
      "silica = 2200\n");   // 8
  EXPECT_CONTAINS(msg, "case.toml:1:1: title: expected a string, found integer 3");
  EXPECT_CONTAINS(msg,
                  "case.toml:3:1: dynamics.steps: expected an integer >= 1, found string \"many\"");
  EXPECT_CONTAINS(msg, "case.toml:4:1: dynamics.gravity: expected true or false, found integer 1");
  EXPECT_CONTAINS(
      msg, "case.toml:6:1: domain.size: expected an array of 3 numbers > 0, found string \"big\"");
  EXPECT_CONTAINS(msg, "case.toml:8:1: materials.silica: expected a table, found integer 2200");
}

TEST(CaseSchema, MissingRequiredKeyIsReportedAtEnclosingTable) {
  const std::string msg = error_of(
      "[dynamics]\n"           // 1
      "safety_factor = 0.4\n"  // 2
      "[materials.silica]\n"   // 3
      "poisson = 0.2\n");      // 4
  EXPECT_CONTAINS(msg,
                  "case.toml:1:2: dynamics.steps: missing required key; expected an integer >= 1");
  // [domain] is absent altogether: the location is the file.
  EXPECT_CONTAINS(
      msg,
      "\ncase.toml: domain.size: missing required key; expected an array of 3 numbers > 0 [m]");
  EXPECT_CONTAINS(msg,
                  "case.toml:3:12: materials.silica.density: missing required key; expected a "
                  "number > 0 [kg/m^3]");
}

TEST(CaseSchema, MissingRequiredTable) {
  const std::string msg = error_of("[dynamics]\nsteps = 1\n[domain]\nsize = [1, 1, 1]\n");
  EXPECT_CONTAINS(msg,
                  "case.toml: materials: missing required table; expected a table with at least 1 "
                  "named entry ([materials.<name>])");
  const std::string empty =
      error_of("[dynamics]\nsteps = 1\n[domain]\nsize = [1, 1, 1]\n[materials]\n");
  EXPECT_CONTAINS(empty, "case.toml:5:2: materials: expected a table with at least 1 named entry");
  EXPECT_CONTAINS(empty, "found none");
}

TEST(CaseSchema, OutOfRangeAndNotAChoice) {
  const std::string msg = error_of(std::string(kValid) +
                                   "safety_factor = 1.5\n"  // 8 (in [materials.silica]: unknown)
                                   "[damping]\n"            // 9
                                   "kind = \"locl\"\n"      // 10
                                   "coefficient = -0.1\n"   // 11
  );
  EXPECT_CONTAINS(msg,
                  "case.toml:10:1: damping.kind: expected one of \"none\", \"local\", \"viscous\", "
                  "found \"locl\"; did you mean \"local\"?");
  EXPECT_CONTAINS(msg,
                  "case.toml:11:1: damping.coefficient: expected a number in [0, 1], found -0.1");

  const std::string range = error_of(
      "[dynamics]\n"
      "steps = 0\n"
      "safety_factor = 1.5\n"
      "[domain]\nsize = [1, 1, 1]\n[materials.a]\ndensity = 1\n");
  EXPECT_CONTAINS(range, "case.toml:2:1: dynamics.steps: expected an integer >= 1, found 0");
  EXPECT_CONTAINS(range,
                  "case.toml:3:1: dynamics.safety_factor: expected a number in (0, 1], found 1.5");
}

TEST(CaseSchema, ArrayAndTableRowLengths) {
  const std::string msg = error_of(
      "[dynamics]\nsteps = 1\n"            // 1-2
      "[domain]\n"                         // 3
      "size = [1, 2]\n"                    // 4
      "origin = [0, \"x\", 0]\n"           // 5
      "[loading]\n"                        // 6
      "curve = [[0, 0], [1e-3, 10, 3]]\n"  // 7
      "[materials.a]\ndensity = 1\n");
  EXPECT_CONTAINS(
      msg, "case.toml:4:1: domain.size: expected an array of 3 numbers > 0, found 2 elements");
  EXPECT_CONTAINS(
      msg, "case.toml:5:1: domain.origin: element 2 of 3: expected a number, found string \"x\"");
  EXPECT_CONTAINS(msg,
                  "case.toml:7:1: loading.curve: row 2 of 2: expected 2 numbers, found 3 elements");

  const std::string short_table = error_of(std::string(kValid) + "[loading]\ncurve = [[0, 0]]\n");
  EXPECT_CONTAINS(short_table,
                  "case.toml:9:1: loading.curve: expected an array of rows of 2 numbers "
                  "(at least 2 rows), found 1 row");

  const cfg::Config c = parse(std::string(kValid) + "[loading]\ncurve = [[0, 0], [1e-3, 10]]\n");
  EXPECT_EQ(c.table("loading.curve"), (std::vector<std::vector<double>>{{0.0, 0.0}, {1e-3, 10.0}}));
  EXPECT_EQ(c.resolved()["loading"]["curve"][1][1], 10.0);
}

TEST(CaseSchema, ReportsAllProblemsAtOnce) {
  const std::string msg = error_of(
      "[dynamics]\n"
      "steps = -3\n"
      "safety_factr = 0.5\n"
      "[domain]\n"
      "size = [1, 1]\n"
      "[materials.a]\n"
      "density = 1\n");
  EXPECT_CONTAINS(msg, "invalid case file 'case.toml' (3 problems):\n");
  EXPECT_EQ(line_count(msg), 4u);
  EXPECT_CONTAINS(msg, "dynamics.steps");
  EXPECT_CONTAINS(msg, "dynamics.safety_factr");
  EXPECT_CONTAINS(msg, "domain.size");
  // In file order.
  EXPECT_LT(msg.find("case.toml:2:1: dynamics.steps"),
            msg.find("case.toml:3:1: dynamics.safety_factr"));
  EXPECT_LT(msg.find("case.toml:3:1: dynamics.safety_factr"),
            msg.find("case.toml:5:1: domain.size"));
}

TEST(CaseSchema, RealOrAuto) {
  const cfg::Config automatic = parse(kValid);
  EXPECT_TRUE(automatic.is_auto("dynamics.dt"));
  EXPECT_THROW((void)automatic.real("dynamics.dt"), cobeam::InternalError);

  const cfg::Config fixed = parse(kValid, {"dynamics.dt=1e-7"});
  EXPECT_FALSE(fixed.is_auto("dynamics.dt"));
  EXPECT_DOUBLE_EQ(fixed.real("dynamics.dt"), 1e-7);
  EXPECT_EQ(fixed.resolved()["dynamics"]["dt"], 1e-7);

  const std::string msg = error_of(
      "[dynamics]\nsteps = 1\n"
      "dt = \"fast\"\n"  // 3
      "[domain]\nsize = [1, 1, 1]\n[materials.a]\ndensity = 1\n");
  EXPECT_CONTAINS(
      msg, "case.toml:3:1: dynamics.dt: expected a number > 0 or \"auto\", found string \"fast\"");
  const std::string negative = error_of(
      "[dynamics]\nsteps = 1\n"
      "dt = -1e-6\n"
      "[domain]\nsize = [1, 1, 1]\n[materials.a]\ndensity = 1\n");
  EXPECT_CONTAINS(negative,
                  "case.toml:3:1: dynamics.dt: expected a number > 0 or \"auto\", found -1e-06");
}

TEST(CaseSchema, OverridesReplaceAndInsert) {
  const cfg::Config c =
      parse(kValid, {"dynamics.steps=200", "damping.kind=viscous", "dynamics.dt = 2e-7",
                     "title=\"quoted\"", "loading.curve=[[0,0],[1,1]]"});
  EXPECT_EQ(c.integer("dynamics.steps"), 200);  // replaced
  EXPECT_EQ(c.where("dynamics.steps").to_string(), "command line --set");
  EXPECT_EQ(c.string("damping.kind"), "viscous");  // inserted; unquoted text is a string
  EXPECT_EQ(c.where("damping.kind").to_string(), "command line --set");
  EXPECT_DOUBLE_EQ(c.real("dynamics.dt"), 2e-7);
  EXPECT_EQ(c.string("title"), "quoted");
  EXPECT_EQ(c.table("loading.curve").size(), 2u);
  EXPECT_EQ(c.resolved()["dynamics"]["steps"], 200);
  // Untouched keys keep their file location.
  EXPECT_EQ(c.where("domain.size").to_string(), "case.toml:5:1");
}

TEST(CaseSchema, OverrideErrorsNameTheCommandLine) {
  const std::string msg =
      error_of(kValid, {"dynamics.steps=abc", "damping.kind=\"strong\"", "dynamics.stpes=3"});
  EXPECT_CONTAINS(
      msg, "command line --set: dynamics.steps: expected an integer >= 1, found string \"abc\"");
  EXPECT_CONTAINS(msg, "command line --set: damping.kind: expected one of");
  EXPECT_CONTAINS(msg, "command line --set: dynamics.stpes: unknown key; did you mean 'steps'?");

  const std::string malformed =
      error_of(kValid, {"dynamics.steps", "=3", "a..b=1", "dynamics.steps="});
  EXPECT_CONTAINS(malformed, "(4 problems)");
  EXPECT_CONTAINS(malformed, "malformed override 'dynamics.steps': expected key.path=value");
  EXPECT_CONTAINS(malformed, "malformed override '=3': the key is empty");
  EXPECT_CONTAINS(malformed, "malformed override 'a..b=1'");
  EXPECT_CONTAINS(malformed, "malformed override 'dynamics.steps='");

  const std::string through_value = error_of(kValid, {"title.x=1"});
  EXPECT_CONTAINS(through_value,
                  "command line --set: title.x: cannot set 'title.x=1': 'title' is string");
}

TEST(CaseSchema, WildcardTablesKeepFileOrder) {
  const cfg::Config c = parse(
      "[dynamics]\nsteps = 1\n[domain]\nsize = [1, 1, 1]\n"
      "[materials.zirconia]\ndensity = 5700\n"
      "[materials.alumina]\ndensity = 3950\npoisson = 0.22\n",
      {"materials.glass.density=2500"});
  EXPECT_EQ(c.names("materials"), (std::vector<std::string>{"zirconia", "alumina", "glass"}));
  EXPECT_DOUBLE_EQ(c.real("materials.alumina.poisson"), 0.22);
  EXPECT_DOUBLE_EQ(c.real("materials.zirconia.poisson"), 0.25);  // default applied per instance
  EXPECT_DOUBLE_EQ(c.real("materials.glass.density"), 2500.0);
  EXPECT_TRUE(c.has("materials.zirconia"));
  EXPECT_EQ(c.where("materials.alumina").to_string(), "case.toml:7:12");
  EXPECT_EQ(c.where("materials.glass").to_string(), "command line --set");
  EXPECT_EQ(c.resolved()["materials"]["glass"]["poisson"], 0.25);
}

TEST(CaseSchema, OverrideWithInlineTable) {
  const cfg::Config c = parse(kValid, {"materials.glass={density = 2500, poisson = 0.2}"});
  EXPECT_EQ(c.names("materials"), (std::vector<std::string>{"silica", "glass"}));
  EXPECT_DOUBLE_EQ(c.real("materials.glass.poisson"), 0.2);
  EXPECT_EQ(c.where("materials.glass.density").to_string(), "command line --set");
  const std::string msg = error_of(kValid, {"materials.glass={density = -1}"});
  EXPECT_CONTAINS(msg, "command line --set: materials.glass.density: expected a number > 0, found -1");
}

TEST(CaseSchema, ArraysOfTables) {
  const std::string text = std::string(kValid) +
                           "[[phases.inclusions]]\n"  // 8
                           "radius = 1e-3\n"          // 9
                           "material = \"silica\"\n"  // 10
                           "[[phases.inclusions]]\n"  // 11
                           "radius = 2e-3\n"          // 12
                           "material = \"silica\"\n"  // 13
                           "seed = 11\n";             // 14
  const cfg::Config c = parse(text, {"phases.inclusions.0.radius=5e-4"});
  EXPECT_EQ(c.count("phases.inclusions"), 2u);
  EXPECT_DOUBLE_EQ(c.real("phases.inclusions.0.radius"), 5e-4);
  EXPECT_DOUBLE_EQ(c.real("phases.inclusions.1.radius"), 2e-3);
  EXPECT_EQ(c.integer("phases.inclusions.0.seed"), 7);
  EXPECT_EQ(c.integer("phases.inclusions.1.seed"), 11);
  EXPECT_EQ(c.where("phases.inclusions.1.seed").to_string(), "case.toml:14:1");
  EXPECT_EQ(c.where("phases.inclusions.0.radius").to_string(), "command line --set");
  const nlohmann::json& r = c.resolved();
  ASSERT_TRUE(r["phases"]["inclusions"].is_array());
  EXPECT_EQ(r["phases"]["inclusions"].size(), 2u);
  EXPECT_EQ(r["phases"]["inclusions"][0]["seed"], 7);
  EXPECT_EQ(r["phases"]["inclusions"][1]["radius"], 2e-3);

  const cfg::Config none = parse(kValid);
  EXPECT_EQ(none.count("phases.inclusions"), 0u);

  const std::string msg = error_of(std::string(kValid) +
                                   "[[phases.inclusions]]\n"  // 8
                                   "radius = 1e-3\n"          // 9
                                   "material = \"silica\"\n"  // 10
                                   "[[phases.inclusions]]\n"  // 11
                                   "radius = -2e-3\n");       // 12
  EXPECT_CONTAINS(
      msg, "case.toml:12:1: phases.inclusions.1.radius: expected a number > 0, found -0.002");
  EXPECT_CONTAINS(
      msg, "case.toml:11:1: phases.inclusions.1.material: missing required key; expected a string");

  const std::string not_array = error_of(std::string(kValid) + "[phases.inclusions]\nradius = 1\n");
  EXPECT_CONTAINS(not_array,
                  "case.toml:8:9: phases.inclusions: expected an array of tables "
                  "([[phases.inclusions]]), found a table");
}

TEST(CaseSchema, OptionalDeclaredTableAbsentMeansNoRequiredKeys) {
  cfg::Schema s;
  s.add(cfg::table("output", "Output settings"));
  s.add(cfg::string("output.folder", "Where to write").required());
  s.add(cfg::integer("output.every", "", "Write every N steps").default_value(100).min(1));
  const cfg::Config absent = cfg::parse_case_string("", "x.toml", s);
  EXPECT_FALSE(absent.has("output"));
  EXPECT_FALSE(absent.has("output.every"));
  const cfg::Config present = cfg::parse_case_string("[output]\nfolder = \"out\"\n", "x.toml", s);
  EXPECT_EQ(present.integer("output.every"), 100);
  EXPECT_THROW(cfg::parse_case_string("[output]\n", "x.toml", s), cobeam::UserError);
}

TEST(CaseSchema, GetterMisuseIsAnInternalError) {
  const cfg::Config c = parse(kValid);
  EXPECT_THROW((void)c.real("dynamics.steps"), cobeam::InternalError);    // wrong kind
  EXPECT_THROW((void)c.integer("dynamics.dt"), cobeam::InternalError);    // wrong kind
  EXPECT_THROW((void)c.real("dynamics.nothing"), cobeam::InternalError);  // not in the schema
  EXPECT_THROW((void)c.table("loading.curve"), cobeam::InternalError);    // optional, absent
  EXPECT_THROW((void)c.has("no.such.key"), cobeam::InternalError);
  EXPECT_THROW((void)c.names("dynamics"), cobeam::InternalError);   // not a wildcard table
  EXPECT_THROW((void)c.count("materials"), cobeam::InternalError);  // not an array of tables
}

TEST(CaseSchema, ProblemsCollectorForCrossChecks) {
  const cfg::Config c = parse(kValid);
  cfg::Problems problems(c.file());
  EXPECT_NO_THROW(problems.throw_if_any());
  problems.add(c.where("dynamics.steps"), "dynamics.steps",
               "must be even when symmetric loading is on");
  problems.add(c.where("loading.curve"), "loading.curve", "is required with dynamics.steps");
  try {
    problems.throw_if_any();
    FAIL() << "expected a UserError";
  } catch (const cobeam::UserError& e) {
    EXPECT_STREQ(e.what(),
                 "invalid case file 'case.toml' (2 problems):\n"
                 "case.toml:3:1: dynamics.steps: must be even when symmetric loading is on\n"
                 "case.toml: loading.curve: is required with dynamics.steps");
  }
}

TEST(CaseSchema, FindMatchesWildcards) {
  const cfg::Schema& s = schema();
  ASSERT_NE(s.find("materials.silica.density"), nullptr);
  EXPECT_EQ(s.find("materials.silica.density")->path, "materials.*.density");
  ASSERT_NE(s.find("phases.inclusions.3.radius"), nullptr);
  EXPECT_EQ(s.find("phases.inclusions.3.radius")->path, "phases.inclusions.[].radius");
  EXPECT_EQ(s.find("phases.inclusions.[].radius")->path, "phases.inclusions.[].radius");
  EXPECT_EQ(s.find("dynamics.dt")->kind, cfg::Kind::real_or_auto);
  EXPECT_EQ(s.find("dynamics"), nullptr);  // an implicit table has no entry
  EXPECT_EQ(s.find("phases.inclusions.x.radius"), nullptr);
  EXPECT_EQ(s.find("nope"), nullptr);
}

TEST(CaseSchema, BadDeclarationsAreInternalErrors) {
  cfg::Schema s;
  EXPECT_THROW(s.add(cfg::real("a.b", "", "no requirement")), cobeam::InternalError);
  EXPECT_THROW(
      s.add(cfg::real("a.c", "", "default out of range").default_value(2.0).range(0.0, 1.0)),
      cobeam::InternalError);
  EXPECT_THROW(s.add(cfg::integer("a.d", "", "real default").default_value(0.5)),
               cobeam::InternalError);
  EXPECT_THROW(s.add(cfg::choice("a.e", {"x", "y"}, "not a choice").default_value("z")),
               cobeam::InternalError);
  EXPECT_THROW(s.add(cfg::string("a.f", "range on a string").optional().min(0.0)),
               cobeam::InternalError);
  s.add(cfg::real("a.g", "", "ok").optional());
  EXPECT_THROW(s.add(cfg::real("a.g", "", "twice").optional()), cobeam::InternalError);
  EXPECT_THROW(s.add(cfg::real("a.g.h", "", "below a value").optional()), cobeam::InternalError);
  EXPECT_THROW(s.add(cfg::real("a..i", "", "empty segment").optional()), cobeam::InternalError);
  // A real default may be written as an integer; it is stored as a real.
  s.add(cfg::real("a.j", "", "ok").default_value(2));
  EXPECT_DOUBLE_EQ(cfg::parse_case_string("", "x.toml", s).real("a.j"), 2.0);
  s.add(cfg::real_table("a.k", "", "table default").default_value({{0, 0}, {1, 1}}).row_length(2));
  EXPECT_EQ(cfg::parse_case_string("", "x.toml", s).table("a.k").size(), 2u);
}

TEST(CaseSchema, MarkdownReferenceMentionsEveryKey) {
  const std::string md = schema().markdown_reference();
  for (const cfg::Entry& e : schema().entries()) {
    EXPECT_CONTAINS(md, "`" + e.path + "`") << e.path;
    EXPECT_CONTAINS(md, e.doc) << e.path;
  }
  EXPECT_CONTAINS(md, "## `[dynamics]`");
  EXPECT_CONTAINS(md, "## Top-level keys");
  EXPECT_CONTAINS(md, "| `dynamics.safety_factor` | real | - | `0.5` | (0, 1] |");
  EXPECT_CONTAINS(md, "`\"none\"`, `\"local\"`, `\"viscous\"`");
  EXPECT_CONTAINS(md, "**required**");
  EXPECT_CONTAINS(md, "`kg/m^3`");
}

TEST(CaseSchema, ParseCaseFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("cobeam_case_schema_" + std::to_string(::getpid()) + ".toml");
  {
    std::ofstream out(path);
    out << kValid;
  }
  const cfg::Config c = cfg::parse_case_file(path.string(), schema());
  EXPECT_EQ(c.file(), path.string());
  EXPECT_EQ(c.where("dynamics.steps").to_string(), path.string() + ":3:1");
  std::filesystem::remove(path);
  EXPECT_THROW(cfg::parse_case_file(path.string(), schema()), cobeam::UserError);
}

TEST(CaseSchema, EditDistance) {
  EXPECT_EQ(cfg::edit_distance("density", "density"), 0u);
  EXPECT_EQ(cfg::edit_distance("densty", "density"), 1u);
  EXPECT_EQ(cfg::edit_distance("safety_facotr", "safety_factor"), 1u);  // a swap counts once
  EXPECT_EQ(cfg::edit_distance("", "abc"), 3u);
  EXPECT_EQ(cfg::edit_distance("kitten", "sitting"), 3u);
}
