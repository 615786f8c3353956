#pragma once
// Internal (nlohmann-json stays inside the library): parse a JSON document or one JSON-lines record, with errors that name
// where it came from and say what is wrong in words, without the library's "[json.exception.…]" tags.

#include <string>

#include <nlohmann/json.hpp>

namespace arena {

/// Parse `text`, a whole JSON document; throws InvalidInput "`where`: not valid JSON at line L, column C: …"
/// or "`where`: a number out of range: …" (e.g. 1e400, beyond the double range).
nlohmann::json parseJsonDocument(const std::string& text, const std::string& where);

/// Parse one line of a JSON-lines file; `where` names the file and the line, so the errors give the column only.
nlohmann::json parseJsonLine(const std::string& line, const std::string& where);

/// Read and parse the JSON file at `path`; `what` names it in the messages ("the result file"). Refuses a
/// directory or a missing file by name.
nlohmann::json readJsonFile(const std::string& path, const std::string& what);

}  // namespace arena
