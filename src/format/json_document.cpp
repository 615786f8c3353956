#include "format/json_document.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "arena/core/error.hpp"

namespace arena {
namespace {

/// nlohmann's what() without its leading "[json.exception.parse_error.101] " tag.
std::string untagged(const nlohmann::json::exception& e) {
  std::string text = e.what();
  if (text.rfind("[json.exception.", 0) == 0) {
    const auto end = text.find("] ");
    if (end != std::string::npos) text.erase(0, end + 2);
  }
  return text;
}

nlohmann::json parse(const std::string& text, const std::string& where, bool one_line) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string detail = untagged(e);  // "parse error at line 1, column 7: syntax error while parsing …"
    const std::string tag = "parse error ";
    if (detail.rfind(tag + "at ", 0) != 0) throw InvalidInput(where + ": not valid JSON: " + detail);
    detail.erase(0, tag.size());  // "at line 1, column 7: …"
    const std::string first_line = "at line 1, ";
    if (one_line && detail.rfind(first_line, 0) == 0) detail = "at " + detail.substr(first_line.size());
    throw InvalidInput(where + ": not valid JSON " + detail);
  } catch (const nlohmann::json::out_of_range& e) {
    throw InvalidInput(where + ": a number out of range: " + untagged(e));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(where + ": not valid JSON: " + untagged(e));
  }
}

}  // namespace

nlohmann::json parseJsonDocument(const std::string& text, const std::string& where) {
  return parse(text, where, false);
}

nlohmann::json parseJsonLine(const std::string& line, const std::string& where) { return parse(line, where, true); }

nlohmann::json readJsonFile(const std::string& path, const std::string& what) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw InvalidInput(path + ": is a directory, not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot read " + what + " (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseJsonDocument(text.str(), path);
}

}  // namespace arena
