#include "import/flat_yaml.h"

#include "import/import_text.h"

namespace sgrl::tools::detail {

namespace {

std::string lineWhere(int line) { return "line " + std::to_string(line); }

// Drops a comment: '#' at the start or after whitespace, outside quotes.
std::string_view stripComment(std::string_view line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

// A scalar with surrounding quotes removed; false if a quote is unbalanced.
bool unquote(std::string_view raw, std::string& out) {
  raw = trim(raw);
  if (!raw.empty() && (raw.front() == '\'' || raw.front() == '"')) {
    if (raw.size() < 2 || raw.back() != raw.front()) return false;
    out = std::string(raw.substr(1, raw.size() - 2));
    return true;
  }
  if (raw.find_first_of("'\"") != std::string_view::npos) return false;
  out = std::string(raw);
  return true;
}

// Hands out the lines of a text one at a time (without the '\n'), counting them from 1.
// Lines are not stored, so memory stays at the size of the text.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  bool next(std::string_view& line) {
    if (done_) return false;
    const std::size_t end = rest_.find('\n');
    line = rest_.substr(0, end);
    if (end == std::string_view::npos)
      done_ = true;
    else
      rest_.remove_prefix(end + 1);
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view rest_;
  bool done_ = false;
  int number_ = 0;
};

// Position of the first ']' in `piece` (npos if none), counting the bytes examined.
std::size_t findListEnd(std::string_view piece, FlatYamlWork* work) {
  const std::size_t found = piece.find(']');
  if (work) work->bytesSearchedForListEnd += found == std::string_view::npos ? piece.size() : found + 1;
  return found;
}

}  // namespace

Result<FlatYaml> parseFlatYaml(std::string_view text, const std::string& source, FlatYamlWork* work) {
  FlatYaml result;
  LineReader reader(text);
  std::string_view rawLine;
  while (reader.next(rawLine)) {
    const int lineNumber = reader.number();
    std::string_view line = stripComment(rawLine);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trim(line).empty()) continue;
    if (trim(line) == "---" && result.empty()) continue;
    if (line.front() == ' ' || line.front() == '\t')
      return importError(source, lineWhere(lineNumber),
                         "indented line " + quoted(trim(line)) + "; expected 'key: value' at the start of the line");
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos)
      return importError(source, lineWhere(lineNumber), "expected 'key: value', got " + quoted(trim(line)));
    const std::string key(trim(line.substr(0, colon)));
    if (key.empty() || key.find_first_of(" \t'\"[]{}") != std::string::npos)
      return importError(source, lineWhere(lineNumber),
                         "bad key " + quoted(key) + "; expected a plain word before ':'");
    if (result.count(key))
      return importError(source, lineWhere(lineNumber) + ", key '" + key + "'",
                         "duplicate key (first on line " + std::to_string(result[key].line) + ")");
    std::string_view rawValue = trim(line.substr(colon + 1));

    FlatYamlValue value;
    value.line = lineNumber;
    if (!rawValue.empty() && rawValue.front() == '[') {
      // Flow list, possibly continued on following lines until ']'. Only the newly
      // appended line is searched, so an unclosed list costs linear time, not quadratic.
      std::string joined(rawValue);
      std::size_t close = findListEnd(joined, work);
      std::string_view nextLine;
      while (close == std::string::npos && reader.next(nextLine)) {
        const std::string_view more = trim(stripComment(nextLine));
        joined += ' ';
        const std::size_t appendedAt = joined.size();
        joined += more;
        const std::size_t found = findListEnd(more, work);
        if (found != std::string_view::npos) close = appendedAt + found;
      }
      if (close == std::string::npos)
        return importError(source, lineWhere(lineNumber) + ", key '" + key + "'",
                           "list has no closing ']' before the end of the file; close it as [a, b, c]");
      if (!trim(std::string_view(joined).substr(close + 1)).empty())
        return importError(source, lineWhere(lineNumber) + ", key '" + key + "'", "unexpected text after ']'");
      value.isList = true;
      std::string_view inner = std::string_view(joined).substr(1, close - 1);
      if (!trim(inner).empty()) {
        while (true) {
          const std::size_t comma = inner.find(',');
          std::string item;
          if (!unquote(inner.substr(0, comma), item) || item.empty() || item.find_first_of("[]{}") != std::string::npos)
            return importError(
                source, lineWhere(lineNumber) + ", key '" + key + "'",
                "bad list item " + quoted(trim(inner.substr(0, comma))) + "; expected [a, b, c] of plain values");
          value.items.push_back(item);
          if (comma == std::string_view::npos) break;
          inner.remove_prefix(comma + 1);
        }
      }
    } else {
      if (rawValue.empty())
        return importError(source, lineWhere(lineNumber) + ", key '" + key + "'",
                           "no value; nested mappings and block lists are not supported");
      if (!unquote(rawValue, value.scalar) || rawValue.front() == '{' || rawValue.front() == '&' ||
          rawValue.front() == '*' || rawValue.front() == '|' || rawValue.front() == '>')
        return importError(source, lineWhere(lineNumber) + ", key '" + key + "'",
                           "unsupported value " + quoted(rawValue) + "; expected a plain or quoted scalar");
    }
    result.emplace(key, std::move(value));
  }
  return result;
}

}  // namespace sgrl::tools::detail
