// Source buffers and diagnostics, in the GCC/Clang format users' editors read:
//   file:line:col: error: message
//   <the source line>
//       ^~~~
// Library code only collects diagnostics; the CLI decides where to print them.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace ltl2cbf {

/// Half-open byte range [begin, end) in a SourceBuffer.
struct SourceRange {
  std::size_t begin = 0;
  std::size_t end = 0;
};

/// 1-based line and character column (not byte) of a byte offset.
struct SourcePosition {
  std::size_t line = 1;
  std::size_t column = 1;
};

/// An immutable text with a display name ("specs/paper.ltl", "<formula>", "<stdin>").
class SourceBuffer {
 public:
  SourceBuffer(std::string name, std::string text);

  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }

  /// Line and column of `offset` (clamped to the text's size). Columns count
  /// UTF-8 characters; a tab counts as advancing to the next multiple of 8.
  SourcePosition position(std::size_t offset) const;
  /// The line containing `offset`, without its end-of-line characters.
  std::string_view line_text(std::size_t offset) const;
  /// Byte offset of the start of the line containing `offset`.
  std::size_t line_start(std::size_t offset) const;

 private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> line_starts_;
};

/// Where a diagnostic points: a range of a source, or nowhere (source null).
struct SourceSite {
  const SourceBuffer* source = nullptr;
  SourceRange range;
};

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  const SourceBuffer* source = nullptr;  // null: no location
  SourceRange range;
  std::string message;
  std::vector<Diagnostic> notes;  // attached to this diagnostic, printed after it
  bool whole_file = false;        // about the source as a whole: "file: error: ...", no line shown
};

/// A list of diagnostics, collected by library passes.
class Diagnostics {
 public:
  Diagnostic& error(const SourceBuffer* source, SourceRange range, std::string message);
  Diagnostic& error(SourceSite at, std::string message) { return error(at.source, at.range, std::move(message)); }
  /// An error about `source` as a whole (a plan file's structure, say).
  Diagnostic& file_error(const SourceBuffer* source, std::string message);
  Diagnostic& warning(const SourceBuffer* source, SourceRange range, std::string message);
  /// Appends every diagnostic of `other` (a pass's tentative findings, kept).
  void append(const Diagnostics& other);
  /// Appends those of `other` not already here (same severity, place and message).
  void append_new(const Diagnostics& other);
  /// Attaches a note to the most recent diagnostic.
  void note(const SourceBuffer* source, SourceRange range, std::string message);

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& all() const { return list_; }
  bool empty() const { return list_.empty(); }

 private:
  std::vector<Diagnostic> list_;
  std::size_t error_count_ = 0;
};

/// Writes one diagnostic (and its notes) in `file:line:col: severity: message`
/// form, followed by the source line and a caret under the range.
void format_diagnostic(std::ostream& out, const Diagnostic& diagnostic);
/// Writes every diagnostic, errors first, each group sorted by location.
void format_diagnostics(std::ostream& out, const Diagnostics& diagnostics);
/// The same, into a string (used by golden tests).
std::string format_diagnostics(const Diagnostics& diagnostics);

}  // namespace ltl2cbf
