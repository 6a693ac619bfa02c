// The cells of an nbformat-4 notebook built from a report folder: Markdown, and code cells whose
// outputs (tables, figures, text) are pre-filled from the folder's files so the notebook reads
// well before it is run. Code comes from the Python snippets in notebooks_export/snippets/,
// compiled into the library.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace campelo::notebook {

class Builder {
 public:
  explicit Builder(std::filesystem::path report_dir) : dir_(std::move(report_dir)) {}

  void Markdown(const std::string& text);
  void Code(const std::string& source);  // no output
  // Code that shows a CSV of the folder; the table (first 40 rows) is its output.
  void Table(const std::string& source, const char* csv_name);
  // Code that draws a figure; the folder's PNG is its output.
  void Figure(const std::string& source, const char* png_name);
  // Code that prints; `text` is its output.
  void Text(const std::string& source, const std::string& text);

  bool Has(const char* name) const { return std::filesystem::exists(dir_ / name); }
  std::string Path(const char* name) const { return (dir_ / name).string(); }
  const std::filesystem::path& dir() const { return dir_; }
  nlohmann::json Document() const;  // the whole notebook

 private:
  std::filesystem::path dir_;
  nlohmann::json cells_ = nlohmann::json::array();
  int count_ = 1;
};

// A snippet by its file name without ".py", each {NAME} replaced by values.at(NAME). Throws
// std::logic_error for an unknown snippet or a placeholder left unfilled.
std::string Snippet(const std::string& name, const std::map<std::string, std::string>& values = {});

}  // namespace campelo::notebook
