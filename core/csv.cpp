#include "core/csv.h"

#include "core/error.h"
#include "core/file_util.h"
#include "core/utf8.h"

namespace campelo {

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return int(i);
  return -1;
}

std::string CsvTable::Where(size_t row, const std::string& column) const {
  return "line " + std::to_string(lines[row]) + " (row " + std::to_string(row + 1) + "), column '" +
         column + "'";
}

int CsvTable::RequireColumn(const std::string& name) const {
  const int c = Column(name);
  if (c < 0) throw FileError(path, "has no column '" + name + "'");
  return c;
}

namespace {

// The delimiter the header row uses outside quotes: ',' unless it has none and has ';' (a
// spreadsheet set to a language whose decimal mark is the comma) or tabs (a TSV).
char HeaderDelimiter(const std::string& text) {
  size_t commas = 0, semicolons = 0, tabs = 0;
  bool quoted = false;
  for (char c : text) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    if (c == '\n') break;
    commas += c == ',', semicolons += c == ';', tabs += c == '\t';
  }
  if (commas) return ',';
  if (semicolons >= tabs && semicolons) return ';';
  return tabs ? '\t' : ',';
}

}  // namespace

CsvTable ReadCsv(const std::string& path) {
  std::string text = ReadWholeFile(path);
  // A spreadsheet's UTF-8 byte-order mark is not part of the first header.
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  CheckUtf8(text, path);
  const char delimiter = HeaderDelimiter(text);
  CsvTable table;
  table.path = path;
  std::vector<std::vector<std::string>> records;
  std::vector<size_t> record_lines;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, field_started = false;
  size_t line = 1, record_line = 1;
  auto end_field = [&] {
    record.push_back(field);
    field.clear();
    field_started = false;
  };
  auto end_record = [&] {
    end_field();
    const bool blank = record.size() == 1 && record[0].empty();
    if (!blank) {
      records.push_back(record);
      record_lines.push_back(record_line);
    }
    record.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == delimiter) {
      end_field();
    } else if (c == '\n') {
      end_record();
      record_line = ++line;
    } else if (c != '\r') {
      field += c;
      field_started = true;
    }
  }
  if (quoted)
    throw FileError(path, "line " + std::to_string(record_line) + ": unterminated quoted field");
  if (!field.empty() || !record.empty()) end_record();
  if (records.empty()) throw FileError(path, "is empty (no header row)");
  table.header = records[0];
  for (std::string& h : table.header) {
    // Tolerate a UTF-8 byte-order mark and surrounding spaces in the header.
    if (h.rfind("\xEF\xBB\xBF", 0) == 0) h = h.substr(3);
    while (!h.empty() && h.back() == ' ') h.pop_back();
    while (!h.empty() && h.front() == ' ') h.erase(h.begin());
  }
  for (size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size()) {
      throw FileError(path, "line " + std::to_string(record_lines[r]) + ": " +
                                std::to_string(records[r].size()) + " fields, but the header has " +
                                std::to_string(table.header.size()));
    }
    table.rows.push_back(records[r]);
    table.lines.push_back(record_lines[r]);
  }
  return table;
}

std::string CsvField(const std::string& value) {
  if (value.find_first_of(",\"\n\r") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string CsvTextField(const std::string& value) {
  const bool formula =
      !value.empty() && std::string("=+-@\t\r").find(value[0]) != std::string::npos;
  return CsvField(formula ? "'" + value : value);
}

}  // namespace campelo
