// No function body in hamilton's headers is longer than a limit (100 lines): given the
// directory that holds include/hamilton's headers, prints every block longer than the limit
// that opens at namespace or class scope (a function body, or an initializer, which none is
// that long) and exits 1 if there is one (0 otherwise). Comments, string and character
// literals and preprocessor lines are blanked first, so that their braces do not count.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// The text with comments, literals and preprocessor lines replaced by spaces (newlines kept).
std::string blanked(const std::string& s) {
  std::string out(s);
  std::size_t i = 0;
  const std::size_t n = s.size();
  bool line_start = true;
  while (i < n) {
    const char c = s[i];
    if (line_start) {
      std::size_t j = i;
      while (j < n && (s[j] == ' ' || s[j] == '\t')) ++j;
      if (j < n && s[j] == '#') {  // a preprocessor line, with its continuations
        while (j < n && !(s[j] == '\n' && s[j - 1] != '\\')) out[j++] = ' ';
        i = j;
        continue;
      }
    }
    line_start = c == '\n';
    if (c == '/' && i + 1 < n && s[i + 1] == '/') {
      while (i < n && s[i] != '\n') out[i++] = ' ';
    } else if (c == '/' && i + 1 < n && s[i + 1] == '*') {
      while (i < n && !(s[i] == '*' && i + 1 < n && s[i + 1] == '/')) {
        if (s[i] != '\n') out[i] = ' ';
        ++i;
      }
      if (i < n) out[i] = out[i + 1] = ' ';
      i += 2;
    } else if (c == '"' || (c == '\'' && !(i > 0 && std::isalnum(static_cast<unsigned char>(s[i - 1]))))) {
      // (A ' after a digit or letter is a digit separator or part of a u8'' prefix.)
      ++i;
      while (i < n && s[i] != c) {
        if (s[i] == '\\') out[i++] = ' ';
        if (i < n && s[i] != '\n') out[i] = ' ';
        ++i;
      }
      ++i;
    } else {
      ++i;
    }
  }
  return out;
}

enum class Scope { name_space, type, block };

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: check_function_length DIR [LIMIT (default 100)]\n";
    return 2;
  }
  const fs::path root(argv[1]);
  const long limit = argc == 3 ? std::stol(argv[2]) : 100;
  const std::regex namespace_head(R"(^\s*(inline\s+)?namespace\b|^\s*extern\s*""\s*$)");
  const std::regex type_head(R"(^\s*(template\s*<[\s\S]*>\s*)?(class|struct|union|enum)\b)");
  int problems = 0;
  std::size_t headers = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".hpp") continue;
    ++headers;
    std::ifstream in(entry.path());
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = blanked(buffer.str());
    struct Open {
      Scope scope;
      long line;
    };
    std::vector<Open> stack;
    std::size_t head_start = 0;
    long line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (c == '\n') {
        ++line;
      } else if (c == '{') {
        const std::string head = text.substr(head_start, i - head_start);
        const Scope parent = stack.empty() ? Scope::name_space : stack.back().scope;
        Scope scope = Scope::block;
        if (parent != Scope::block) {
          if (std::regex_search(head, namespace_head)) {
            scope = Scope::name_space;
          } else if (std::regex_search(head, type_head)) {
            scope = Scope::type;
          }
        }
        stack.push_back({scope, line});
        head_start = i + 1;
      } else if (c == '}') {
        if (stack.empty()) {
          std::cout << entry.path().generic_string() << ":" << line << ": unbalanced '}'\n";
          ++problems;
          break;
        }
        const Open open = stack.back();
        stack.pop_back();
        const Scope parent = stack.empty() ? Scope::name_space : stack.back().scope;
        const long length = line - open.line + 1;
        if (open.scope == Scope::block && parent != Scope::block && length > limit) {
          std::cout << fs::relative(entry.path(), root).generic_string() << ":" << open.line << ": a function body of "
                    << length << " lines (the limit is " << limit << ")\n";
          ++problems;
        }
        head_start = i + 1;
      } else if (c == ';') {
        head_start = i + 1;
      }
    }
  }
  if (headers == 0) {
    std::cout << "no headers under " << root << '\n';
    return 1;
  }
  std::cout << headers << " headers, " << problems << " problem(s)\n";
  return problems == 0 ? 0 : 1;
}
