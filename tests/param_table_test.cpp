// The parameter table: exact text conversions, engine groups, and the places
// generated from it (--help, the report) or written by hand from it (the
// synopsis in docs/cli.md) agreeing with it.
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/param_table.hpp"
#include "io/sequence.hpp"
#include "support/support.hpp"
#include "io/text.hpp"

namespace esoc::test {
namespace {

std::string run(const std::string& args) {
  FILE* p = ::popen((std::string(ESOC_CLI) + " " + args + " 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof(buf), p)) > 0;) out.append(buf, n);
  ::pclose(p);
  return out;
}

int exit_code(const std::string& args) {
  const int status = std::system((std::string(ESOC_CLI) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ParamTable, EveryValueReadsBackExactly) {
  for (const Engine engine : {Engine::Paper, Engine::Hash}) {
    const Params p = engine_defaults(engine);
    for (const ParamField& f : param_fields()) {
      if (f.group == ParamGroup::Engine) continue;
      Params q = p;
      f.set(q, f.get(p));
      EXPECT_EQ(f.get(q), f.get(p)) << f.name;
    }
  }
  for (const double v : {0.1, 0.035, -0.38, 1.0 / 3.0, 1e-9, 123456.789})
    EXPECT_EQ(std::strtod(exact_text(v).c_str(), nullptr), v) << exact_text(v);
  EXPECT_EQ(exact_text(0.1), "0.1");
}

const ParamField& field(const std::string& name) {
  const ParamField* f = find_param(name);
  if (!f) throw std::logic_error("no parameter " + name);
  return *f;
}

TEST(ParamTable, BadValuesAreRefusedNamingWhatWasExpected) {
  Params p;
  EXPECT_THROW(field("range").set(p, "2m"), std::invalid_argument);
  EXPECT_THROW(field("map-capacity").set(p, "1.5"), std::invalid_argument);
  EXPECT_THROW(field("map-transform").set(p, "3d"), std::invalid_argument);
  EXPECT_THROW(field("engine").set(p, "octree"), std::invalid_argument);
}

TEST(ParamTable, AFlagTheEngineDoesNotUseIsAUsageErrorNamingIt) {
  EXPECT_EQ(exit_code("map --input x --out y --engine hash --neighbour 5"), 2);
  EXPECT_NE(run("map --input x --out y --engine hash --quadrant-capacity 7").find(
                "--quadrant-capacity is a paper engine parameter; --engine hash does not use it"),
            std::string::npos);
  EXPECT_NE(run("map --input x --out y --engine hash --map-transform 6dof").find("--map-transform is a paper engine"),
            std::string::npos);
  EXPECT_NE(run("map --input x --out y --leaf 0.2").find("--leaf is a hash engine parameter; --engine paper"),
            std::string::npos);
  EXPECT_EQ(exit_code("map --input x --out y --engine hash --onchip"), 2);
}

TEST(ParamTable, EvaluateTakesTheEngineFromTheMapsRecord) {
  const std::string dir = temp_dir("record");
  ASSERT_EQ(exit_code("simulate --out " + dir + "/seq --scans 20"), 0);
  ASSERT_EQ(exit_code("map --backend reference --engine hash --input " + dir + "/seq --out " + dir + "/m.pcd"), 0);
  EXPECT_NE(run("evaluate " + dir + "/m.pcd --neighbour 5").find("--neighbour is a paper engine parameter"),
            std::string::npos);
  EXPECT_EQ(exit_code("evaluate " + dir + "/m.pcd --min-points 2"), 0);
}

// The line of `text` that starts (after blanks) with `start`, or "".
std::string line_starting(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(' ') != std::string::npos && line.substr(line.find_first_not_of(' ')).rfind(start, 0) == 0)
      return line;
  return "";
}

TEST(ParamTable, HelpListsEveryParameterWithItsDefault) {
  const std::string help = run("--help");
  for (const ParamField& f : param_fields()) {
    const Params& d = engine_defaults(engine_uses(Engine::Paper, f.group) ? Engine::Paper : Engine::Hash);
    const std::string line = line_starting(help, "--" + std::string(f.name) + " " + f.metavar);
    EXPECT_NE(line, "") << f.name;
    const std::string value = "[" + f.get(d);
    const auto at = line.rfind(value);
    ASSERT_NE(at, std::string::npos) << line;
    EXPECT_TRUE(line[at + value.size()] == ']' || line[at + value.size()] == ';') << line;
  }
}

// The "parameters, by group" block of docs/cli.md lists the table's flags,
// group by group, in the table's order, with their metavariables: lines
// "  GROUP: [--name METAVAR] ..." and continuation lines.
TEST(ParamTable, TheSynopsisInTheDocsListsEveryParameterByGroup) {
  const std::string doc = read_file(std::string(ESOC_SOURCE_DIR) + "/docs/cli.md");
  const auto start = doc.find("parameters, by group");
  ASSERT_NE(start, std::string::npos);
  const std::string block = doc.substr(start, doc.find("```", start) - start);
  std::map<std::string, std::vector<std::string>> listed;
  std::string group;
  std::istringstream in(block);
  std::getline(in, group);  // the heading
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon != std::string::npos && line.rfind("  ", 0) == 0 && line[2] != ' ') group = line.substr(2, colon - 2);
    for (auto open = line.find("[--"); open != std::string::npos; open = line.find("[--", open + 1)) {
      const auto close = line.find(']', open);
      ASSERT_NE(close, std::string::npos) << line;
      listed[group].push_back(line.substr(open + 3, close - open - 3));
    }
  }
  std::map<std::string, std::vector<std::string>> table;
  for (const ParamField& f : param_fields())
    table[group_name(f.group)].push_back(std::string(f.name) + " " + f.metavar);
  EXPECT_EQ(listed, table);
}

// The one default that follows another flag besides --leaf: the bound on
// weakly seen directions is the drift's (params.hpp) unless it is given.
TEST(ParamTable, AHandHeldOdometryLowersTheDegeneracyBoundUnlessItIsGiven) {
  const std::string dir = temp_dir("drift");
  ASSERT_EQ(exit_code("simulate --out " + dir + "/seq --scans 5"), 0);
  const auto bound = [&](const std::string& flags) {
    const std::string map = "map --backend reference --engine hash --input " + dir + "/seq --out " + dir +
                            "/m.pcd --report " + dir + "/r.json " + flags;
    EXPECT_EQ(exit_code(map), 0) << map;
    return nlohmann::json::parse(read_file(dir + "/r.json")).at("params").at("registration-degeneracy").get<double>();
  };
  EXPECT_EQ(bound(""), default_registration_degeneracy(OdometryDrift::Planar));
  EXPECT_EQ(bound("--odometry-drift 6dof"), default_registration_degeneracy(OdometryDrift::SixDof));
  EXPECT_EQ(bound("--odometry-drift 6dof --registration-degeneracy 0.02"), 0.02);
  EXPECT_EQ(bound("--registration-degeneracy 0.02"), 0.02);
}

TEST(ParamTable, TheReportHoldsEveryParameter) {
  const std::string dir = temp_dir("report");
  ASSERT_EQ(exit_code("simulate --out " + dir + "/seq --scans 20"), 0);
  ASSERT_EQ(exit_code("map --backend reference --engine hash --min-points 2 --input " + dir + "/seq --out " + dir +
                      "/m.pcd --report " + dir + "/r.json"),
            0);
  const std::string report = read_file(dir + "/r.json");
  // As the run resolved them: the hash engine's with its first scan.
  const std::vector<float> first = Sequence::open(dir + "/seq").load(0);
  const Params p = resolve_params({{"engine", "hash"}, {"min-points", "2"}}, &first);
  EXPECT_EQ(p.hash.platform, Platform::Ground);
  const auto params = nlohmann::json::parse(report).at("params");
  for (const ParamField& f : param_fields()) {
    const nlohmann::json value = f.numeric ? nlohmann::json::parse(f.get(p)) : nlohmann::json(f.get(p));
    EXPECT_EQ(params.at(f.name), value) << f.name;
  }
}

}  // namespace
}  // namespace esoc::test
