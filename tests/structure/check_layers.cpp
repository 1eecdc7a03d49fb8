// The include rule of hamilton's headers (docs/internals.md), checked on a directory that
// holds a copy of include/hamilton: given that directory, prints every include of one
// hamilton header by another that breaks the rule, and every include cycle, and exits 1 if
// there is any (0 otherwise).
//
// The layers, bottom to top:
//   core/     configuration, scalar helpers, trigonometry, dispatch: includes core/ only;
//   kernels/  SIMD kernels on raw arrays: includes core/ and kernels/ only;
//   impl/     the bodies behind the public headers, and the public headers themselves
//             (hamilton/*.hpp): include anything below, each other, never in a cycle.
// Any other directory under hamilton/ is an error: a new layer is added here first.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// The layer of a header path relative to the hamilton directory: 0 core, 1 kernels,
/// 2 impl and public; -1 for an unknown directory.
int layer_of(const std::string& path) {
  const auto slash = path.find('/');
  if (slash == std::string::npos) return 2;
  const std::string dir = path.substr(0, slash);
  if (dir == "core") return 0;
  if (dir == "kernels") return 1;
  if (dir == "impl") return 2;
  return -1;
}

const char* layer_name(int layer) {
  switch (layer) {
    case 0:
      return "core";
    case 1:
      return "kernels";
    case 2:
      return "impl/public";
    default:
      return "unknown";
  }
}

using Graph = std::map<std::string, std::vector<std::string>>;

/// Depth-first search for cycles; reports each back edge's cycle once.
void find_cycles(const Graph& graph, const std::string& node, std::map<std::string, int>& state,
                 std::vector<std::string>& stack, int& problems) {
  state[node] = 1;
  stack.push_back(node);
  const auto it = graph.find(node);
  if (it != graph.end()) {
    for (const std::string& next : it->second) {
      if (state[next] == 1) {
        std::cout << "include cycle:";
        bool on = false;
        for (const std::string& s : stack) {
          if (s == next) on = true;
          if (on) std::cout << ' ' << s << " ->";
        }
        std::cout << ' ' << next << '\n';
        ++problems;
      } else if (state[next] == 0) {
        find_cycles(graph, next, state, stack, problems);
      }
    }
  }
  stack.pop_back();
  state[node] = 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_layers DIR (the directory named hamilton under include/)\n";
    return 2;
  }
  const fs::path root(argv[1]);
  if (!fs::is_directory(root)) {
    std::cerr << "check_layers: " << root << " is not a directory\n";
    return 2;
  }
  const std::regex include_line(R"(^\s*#\s*include\s*[<"]hamilton/([^>"]+)[>"])");
  Graph graph;
  int problems = 0;
  std::size_t headers = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".hpp") continue;
    ++headers;
    const std::string from = fs::relative(entry.path(), root).generic_string();
    const int from_layer = layer_of(from);
    if (from_layer < 0) {
      std::cout << from << ": in a directory that is no layer (core, kernels, impl)\n";
      ++problems;
      continue;
    }
    graph[from];
    std::ifstream in(entry.path());
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      std::smatch m;
      if (!std::regex_search(line, m, include_line)) continue;
      const std::string to = m[1].str();
      graph[from].push_back(to);
      const int to_layer = layer_of(to);
      if (!fs::exists(root / to)) {
        std::cout << from << ":" << line_no << ": includes " << to << ", which does not exist\n";
        ++problems;
      } else if (to_layer < 0 || to_layer > from_layer) {
        std::cout << from << ":" << line_no << ": includes " << to << " (" << layer_name(to_layer)
                  << "), a layer above its own (" << layer_name(from_layer) << ")\n";
        ++problems;
      }
    }
  }
  std::map<std::string, int> state;
  std::vector<std::string> stack;
  for (const auto& node : graph) {
    if (state[node.first] == 0) find_cycles(graph, node.first, state, stack, problems);
  }
  if (headers == 0) {
    std::cout << "no headers under " << root << '\n';
    return 1;
  }
  std::cout << headers << " headers, " << problems << " problem(s)\n";
  return problems == 0 ? 0 : 1;
}
