// A small RFC 4180 CSV reader (quoted fields, doubled quotes, CRLF) that keeps line numbers for
// error messages. Used for votes, questions, rules, published tables and light guides. The
// dialects spreadsheets export are read too: a UTF-8 byte-order mark, and ';' or tab as the
// delimiter when the header row has no comma.
#pragma once

#include <string>
#include <vector>

namespace campelo {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each padded or checked to header.size()
  std::vector<size_t> lines;                   // 1-based file line of each row

  // Column index by name; -1 when absent.
  int Column(const std::string& name) const;
  // Column index by name; throws InputError naming the file when absent.
  int RequireColumn(const std::string& name) const;
  // "line L (row R), column 'C'" for messages about a cell (row: 0-based index into rows).
  std::string Where(size_t row, const std::string& column) const;
};

// Throws InputError naming the file (and line) when unreadable, empty or ragged.
CsvTable ReadCsv(const std::string& path);

// Quotes a field when needed.
std::string CsvField(const std::string& value);
// A field of free text (a name, a subject's answer) as CsvField, with a ' before text a
// spreadsheet would run as a formula (=, +, -, @, tab or CR first: OWASP's CSV injection rule).
std::string CsvTextField(const std::string& value);

}  // namespace campelo
