// The layering of src/, read from the include lines of every source file: the
// engine knows neither Qt nor VTK, its public headers include Eigen and the
// project's own headers only (no yaml-cpp, JSON, OpenMP, OpenCV or PCL), a folder
// includes only the folders below it (docs/architecture.md), there is no include
// cycle, and no source file is over 600 lines. Each rule is checked on the real
// tree and shown to catch a made-up violation.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// A source file: its path under src/ ("edges/voxel_grid.h") and its text.
using Tree = std::map<std::string, std::string>;

// What each folder may include besides itself. A folder missing here is a finding:
// a new module says where it stands.
const std::map<std::string, std::set<std::string>> kAllowed = {
    {"core", {}},
    {"sim", {"core"}},
    {"edges", {"core"}},
    {"seam", {"core"}},
    {"calib", {"core"}},
    {"poses", {"core"}},
    {"registration", {"core"}},
    {"edit", {"core", "edges"}},
    {"capture", {"core", "sim"}},
    {"cli", {"core", "sim", "edges", "seam", "calib", "poses", "registration", "edit", "capture"}},
    {"app", {"core", "sim", "edges", "seam", "calib", "poses", "registration", "edit", "capture"}},
};

std::string moduleOf(const std::string& path) { return path.substr(0, path.find('/')); }

bool isHeader(const std::string& path) { return path.size() > 2 && path.compare(path.size() - 2, 2, ".h") == 0; }

struct Include {
  std::string target;  // as written
  bool quoted = false;
};

std::vector<Include> includesOf(const std::string& text) {
  static const std::regex line(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line)) out.push_back({m[2].str(), m[1].str() == "\""});
  }
  return out;
}

bool startsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// Qt or VTK outside the workbench.
std::vector<std::string> guiInEngine(const Tree& tree) {
  std::vector<std::string> out;
  for (const auto& [path, text] : tree) {
    if (moduleOf(path) == "app") continue;
    for (const Include& inc : includesOf(text))
      if (!inc.quoted && (startsWith(inc.target, "Q") || startsWith(inc.target, "vtk") || startsWith(inc.target, "Qt")))
        out.push_back(path + " includes <" + inc.target + ">");
  }
  return out;
}

// Heavy or third-party headers in the engine's public headers.
std::vector<std::string> heavyPublicHeaders(const Tree& tree) {
  static const std::vector<std::string> kHeavy = {"yaml-cpp", "nlohmann", "omp.h", "opencv", "pcl", "CLI/"};
  std::vector<std::string> out;
  for (const auto& [path, text] : tree) {
    const std::string m = moduleOf(path);
    if (!isHeader(path) || m == "app" || m == "cli") continue;
    for (const Include& inc : includesOf(text))
      for (const std::string& h : kHeavy)
        if (!inc.quoted && startsWith(inc.target, h)) out.push_back(path + " includes <" + inc.target + ">");
  }
  return out;
}

// A folder including one it may not (or a folder the rules do not know).
std::vector<std::string> layerViolations(const Tree& tree) {
  std::vector<std::string> out;
  for (const auto& [path, text] : tree) {
    const std::string from = moduleOf(path);
    const auto rule = kAllowed.find(from);
    if (rule == kAllowed.end()) {
      out.push_back(path + ": the folder '" + from + "' has no layering rule");
      continue;
    }
    for (const Include& inc : includesOf(text)) {
      if (!inc.quoted || inc.target.find('/') == std::string::npos) continue;
      const std::string to = moduleOf(inc.target);
      if (to != from && !rule->second.count(to) && kAllowed.count(to))
        out.push_back(path + " (" + from + ") includes " + inc.target + " (" + to + ")");
    }
  }
  return out;
}

// A cycle of quoted includes between files of the tree, as "a -> b -> a".
std::vector<std::string> includeCycles(const Tree& tree) {
  std::map<std::string, std::vector<std::string>> edges;
  for (const auto& [path, text] : tree)
    for (const Include& inc : includesOf(text))
      if (inc.quoted && tree.count(inc.target)) edges[path].push_back(inc.target);
  std::map<std::string, int> state;  // 1 on the stack, 2 done
  std::vector<std::string> stack, out;
  std::function<void(const std::string&)> visit = [&](const std::string& f) {
    state[f] = 1;
    stack.push_back(f);
    for (const std::string& g : edges[f]) {
      if (state[g] == 1) {
        std::string cycle;
        for (auto it = std::find(stack.begin(), stack.end(), g); it != stack.end(); ++it) cycle += *it + " -> ";
        out.push_back(cycle + g);
      } else if (state[g] == 0) {
        visit(g);
      }
    }
    stack.pop_back();
    state[f] = 2;
  };
  for (const auto& [path, text] : tree)
    if (state[path] == 0) visit(path);
  return out;
}

std::vector<std::string> longFiles(const Tree& tree, std::size_t limit) {
  std::vector<std::string> out;
  for (const auto& [path, text] : tree) {
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (lines > limit) out.push_back(path + ": " + std::to_string(lines) + " lines");
  }
  return out;
}

Tree readTree(const fs::path& root) {
  Tree tree;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    tree[fs::relative(e.path(), root).generic_string()] = text.str();
  }
  return tree;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "\n  " + x;
  return s;
}

const Tree& sourceTree() {
  static const Tree tree = readTree(fs::path(SEAMLINE_SOURCE_DIR) / "src");
  return tree;
}

TEST(Layering, TheTreeIsRead) {
  EXPECT_GT(sourceTree().size(), 150u);
  EXPECT_TRUE(sourceTree().count("edges/edge_pipeline.cpp"));
}

TEST(Layering, TheEngineKnowsNeitherQtNorVtk) {
  EXPECT_TRUE(guiInEngine(sourceTree()).empty()) << joined(guiInEngine(sourceTree()));
  EXPECT_EQ(guiInEngine({{"edges/bad.cpp", "#include <QString>\n"}}).size(), 1u);
  EXPECT_EQ(guiInEngine({{"core/bad.h", "  #include <vtkActor.h>\n"}}).size(), 1u);
  EXPECT_TRUE(guiInEngine({{"app/fine.cpp", "#include <QString>\n"}}).empty());
}

TEST(Layering, PublicEngineHeadersStayLight) {
  EXPECT_TRUE(heavyPublicHeaders(sourceTree()).empty()) << joined(heavyPublicHeaders(sourceTree()));
  EXPECT_EQ(heavyPublicHeaders({{"calib/bad.h", "#include <nlohmann/json.hpp>\n"}}).size(), 1u);
  EXPECT_TRUE(heavyPublicHeaders({{"calib/fine.cpp", "#include <nlohmann/json.hpp>\n"}}).empty());
}

TEST(Layering, AFolderIncludesOnlyTheFoldersBelowIt) {
  EXPECT_TRUE(layerViolations(sourceTree()).empty()) << joined(layerViolations(sourceTree()));
  EXPECT_EQ(layerViolations({{"edges/bad.cpp", "#include \"edit/line_set.h\"\n"}}).size(), 1u);
  EXPECT_EQ(layerViolations({{"core/bad.cpp", "#include \"app/session.h\"\n"}}).size(), 1u);
  EXPECT_EQ(layerViolations({{"newthing/x.cpp", "#include \"core/types.h\"\n"}}).size(), 1u);
  EXPECT_TRUE(layerViolations({{"edit/fine.cpp", "#include \"edges/edge_types.h\"\n"}}).empty());
}

TEST(Layering, NoIncludeCycle) {
  EXPECT_TRUE(includeCycles(sourceTree()).empty()) << joined(includeCycles(sourceTree()));
  const Tree cyclic = {{"core/a.h", "#include \"core/b.h\"\n"}, {"core/b.h", "#include \"core/a.h\"\n"}};
  ASSERT_EQ(includeCycles(cyclic).size(), 1u);
  EXPECT_NE(includeCycles(cyclic).front().find("core/a.h -> core/b.h -> core/a.h"), std::string::npos);
}

TEST(Layering, NoSourceFileOver600Lines) {
  EXPECT_TRUE(longFiles(sourceTree(), 600).empty()) << joined(longFiles(sourceTree(), 600));
  EXPECT_EQ(longFiles({{"core/long.cpp", std::string(601, '\n')}}, 600).size(), 1u);
}

}  // namespace
