// The layers of the project and what each may include (README, "Layout"):
//
//   src/ (vic/)  <-  sim/ (vic/sim/)  <-  designer/ (vic/designer/)
//                                     <-  io/ (vic/io/)  <-  report/ (vic/report/)  <-  cli/
//                                     <-  io/  <-  mujoco/ (vic/mujoco/, with VIC_WITH_MUJOCO)
//   output/ (vic/output/)  <-  io/, report/, cli/
//
// - output/ stages a command's files and handles signals; it includes
//   nothing of ours but the one error type of bad input,
//   vic/io/input_error.h (header only, nothing of io is linked).
// - io/ holds the file formats of the model's own types. It includes no
//   report header, and no designer header except in the reader of the
//   design problem (design_problem_yaml), whose whole job is to build a
//   design::DesignProblem, and in the certificate (certificate_json), the
//   record of a schedule assessed against one; no other io file includes
//   the problem's reader.
// - report/ holds the views of results and may take the designer's result
//   types directly; nothing below it includes a report header.
// - The designer knows no file format, the simulator no designer, and the
//   library (src/) none of the others.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot(VIC_SOURCE_DIR);

// The quoted includes of a file: "vic/io/schedule_io.h", "vic/designer/designer.h".
std::vector<std::string> Includes(const fs::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in) << file;
  std::vector<std::string> out;
  const std::regex include(R"(^\s*#\s*include\s*"([^"]+)\")");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, include)) out.push_back(m[1]);
  }
  return out;
}

// The layer an include names: "sim", "designer", "io", "report", "output", or "core"
// for the library's own "vic/x.h"; "" for a header next to the file.
std::string LayerOf(const std::string& include) {
  static const std::regex sub(R"(^vic/([a-z_]+)/)");
  std::smatch m;
  if (std::regex_search(include, m, sub)) return m[1];
  return include.rfind("vic/", 0) == 0 ? "core" : "";
}

// Each folder and the layers its files may include besides its own.
struct Layer {
  std::string folder, name;
  std::set<std::string> may_include;
};
const std::vector<Layer>& Layers() {
  static const std::vector<Layer> layers = {
      {"src", "core", {}},
      {"output", "output", {}},
      {"sim", "sim", {"core"}},
      {"designer", "designer", {"core", "sim"}},
      {"io", "io", {"core", "sim", "output"}},
      {"report", "report", {"core", "sim", "designer", "io", "output"}},
      {"mujoco", "mujoco", {"core", "sim", "io"}},
  };
  return layers;
}

std::vector<fs::path> Sources(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".h" || ext == ".cc" || ext == ".in") files.push_back(e.path());
  }
  return files;
}

// The io files of the design problem's file format.
bool IsProblemReader(const fs::path& file) {
  const std::string name = file.filename().string();
  // The problem file's reader and writer, and the problem built from a
  // URDF leg and written as problem.yaml (vic design --leg).
  return name == "design_problem_yaml.h" || name == "design_problem_yaml.cc" ||
         name == "design_problem_writer.cc" || name == "leg_design_problem.h" ||
         name == "leg_design_problem.cc" || name == "default_design_problem.cc.in";
}

// The io files that may include the designer: the design problem's file
// format, and the certificate's, a schedule assessed against a problem
// (it takes the designer's assessment, scenarios and limits as they are).
bool SeesTheDesigner(const fs::path& file) {
  const std::string name = file.filename().string();
  return IsProblemReader(file) || name == "certificate_json.h" || name == "certificate_json.cc";
}

// The layer called `name`.
const Layer& LayerNamed(const std::string& name) {
  for (const Layer& layer : Layers()) {
    if (layer.name == name) return layer;
  }
  ADD_FAILURE() << "no layer " << name;
  return Layers().front();
}

// The include `file` may not have, or "" when every one is allowed.
std::string ForbiddenInclude(const Layer& layer, const fs::path& file) {
  for (const std::string& inc : Includes(file)) {
    const std::string to = LayerOf(inc);
    // output/ takes io's error type of bad input and nothing else of io.
    if (layer.name == "output" && inc == "vic/io/input_error.h") continue;
    if (to.empty() || to == layer.name || layer.may_include.count(to)) {
      if (layer.name == "io" && inc == "vic/io/design_problem_yaml.h" && !IsProblemReader(file))
        return inc;
      continue;
    }
    if (layer.name == "io" && to == "designer" && SeesTheDesigner(file)) continue;
    return inc;
  }
  return "";
}

TEST(Layering, EveryFileIncludesOnlyTheLayersBelowIt) {
  for (const Layer& layer : Layers()) {
    const std::vector<fs::path> files = Sources(kRoot / layer.folder);
    EXPECT_GT(files.size(), 2u) << layer.folder << "/ not found under " << kRoot;
    for (const fs::path& f : files) {
      EXPECT_EQ(ForbiddenInclude(layer, f), "") << f << " reaches above its layer";
    }
  }
}

TEST(Layering, TheRulesCatchAViolation) {
  const Layer& io = LayerNamed("io");
  const fs::path dir = fs::temp_directory_path() / "vic_layering_test";
  fs::create_directories(dir);
  const auto check_in = [&](const Layer& layer, const std::string& name, const std::string& text) {
    const fs::path f = dir / name;
    std::ofstream(f) << text;
    return ForbiddenInclude(layer, f);
  };
  const auto check = [&](const std::string& name, const std::string& text) {
    return check_in(io, name, text);
  };
  EXPECT_EQ(check("a.cc", "#include \"vic/report/plot.h\"\n"), "vic/report/plot.h");
  EXPECT_EQ(check("b.h", "  # include \"vic/designer/designer.h\"\n"), "vic/designer/designer.h");
  // The problem reader reaches the designer, and anything including it would.
  EXPECT_EQ(check("c.cc", "#include \"vic/io/design_problem_yaml.h\"\n"),
            "vic/io/design_problem_yaml.h");
  EXPECT_EQ(check("design_problem_yaml.cc", "#include \"vic/designer/design_problem.h\"\n"), "");
  // The certificate takes the designer's assessment, but not the problem's reader.
  EXPECT_EQ(check("certificate_json.h", "#include \"vic/designer/acceptance.h\"\n"), "");
  EXPECT_EQ(check("certificate_json.cc", "#include \"vic/io/design_problem_yaml.h\"\n"),
            "vic/io/design_problem_yaml.h");
  EXPECT_EQ(check("certificate_check.cc", "#include \"vic/designer/acceptance.h\"\n"),
            "vic/designer/acceptance.h");
  EXPECT_EQ(check("d.cc", "#include \"vic/sim/simulator.h\"\n#include \"vic/schedule.h\"\n"), "");
  EXPECT_EQ(check("e.cc", "#include \"vic/output/write_file.h\"\n"), "");
  // output/ takes io's error type and nothing else of ours.
  const Layer& output = LayerNamed("output");
  EXPECT_EQ(check_in(output, "f.cc", "#include \"vic/io/input_error.h\"\n"), "");
  EXPECT_EQ(
      check_in(output, "g.cc", "#include \"vic/io/input_error.h\"\n#include \"vic/io/sha256.h\"\n"),
      "vic/io/sha256.h");
  EXPECT_EQ(check_in(output, "h.cc", "#include \"vic/check.h\"\n"), "vic/check.h");
  // The designer, which knows no file, does not write one either.
  EXPECT_EQ(check_in(LayerNamed("designer"), "i.cc", "#include \"vic/output/output_set.h\"\n"),
            "vic/output/output_set.h");
  fs::remove_all(dir);
}

}  // namespace
