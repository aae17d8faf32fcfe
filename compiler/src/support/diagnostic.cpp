#include "ltl2cbf/support/diagnostic.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace ltl2cbf {
namespace {

constexpr std::size_t kTabWidth = 8;

bool is_utf8_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// A displayable copy of a source line: control bytes and bytes that are not
// valid UTF-8 lead/continuation sequences become '?', tabs become spaces, so
// that one character of the copy is one column of the caret line.
struct DisplayLine {
  std::string text;
  std::vector<std::size_t> column_of_byte;  // display column of each source byte
};

DisplayLine make_display_line(std::string_view line) {
  DisplayLine d;
  d.column_of_byte.resize(line.size() + 1, 0);
  std::size_t column = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    const auto c = static_cast<unsigned char>(line[i]);
    std::size_t length = 1;
    if (c >= 0xC2 && c <= 0xF4) {
      length = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
      bool valid = i + length <= line.size();
      for (std::size_t k = 1; valid && k < length; ++k)
        valid = is_utf8_continuation(static_cast<unsigned char>(line[i + k]));
      if (!valid) length = 0;
    } else if (c >= 0x80) {
      length = 0;
    }
    if (length == 0) {  // invalid byte: shown as '?'
      d.column_of_byte[i] = column;
      d.text += '?';
      ++column;
      ++i;
      continue;
    }
    for (std::size_t k = 0; k < length; ++k) d.column_of_byte[i + k] = column;
    if (c == '\t') {
      const std::size_t next = (column / kTabWidth + 1) * kTabWidth;
      d.text.append(next - column, ' ');
      column = next;
    } else if (c < 0x20 || c == 0x7F) {
      d.text += '?';
      ++column;
    } else {
      d.text.append(line.substr(i, length));
      ++column;
    }
    i += length;
  }
  d.column_of_byte[line.size()] = column;
  return d;
}

}  // namespace

SourceBuffer::SourceBuffer(std::string name, std::string text) : name_(std::move(name)), text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

std::size_t SourceBuffer::line_start(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  return *(it - 1);
}

std::string_view SourceBuffer::line_text(std::size_t offset) const {
  const std::size_t start = line_start(offset);
  std::size_t end = text_.find('\n', start);
  if (end == std::string::npos) end = text_.size();
  if (end > start && text_[end - 1] == '\r') --end;
  return std::string_view(text_).substr(start, end - start);
}

SourcePosition SourceBuffer::position(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t line = static_cast<std::size_t>(it - line_starts_.begin());
  const std::size_t start = *(it - 1);
  std::string_view line_view = line_text(offset);
  const std::size_t in_line = std::min(offset - start, line_view.size());
  const DisplayLine d = make_display_line(line_view);
  return SourcePosition{line, d.column_of_byte[in_line] + 1};
}

Diagnostic& Diagnostics::error(const SourceBuffer* source, SourceRange range, std::string message) {
  ++error_count_;
  list_.push_back(Diagnostic{Severity::Error, source, range, std::move(message), {}});
  return list_.back();
}

Diagnostic& Diagnostics::file_error(const SourceBuffer* source, std::string message) {
  Diagnostic& d = error(source, {0, 0}, std::move(message));
  d.whole_file = true;
  return d;
}

Diagnostic& Diagnostics::warning(const SourceBuffer* source, SourceRange range, std::string message) {
  list_.push_back(Diagnostic{Severity::Warning, source, range, std::move(message), {}});
  return list_.back();
}

void Diagnostics::append(const Diagnostics& other) {
  list_.insert(list_.end(), other.list_.begin(), other.list_.end());
  error_count_ += other.error_count_;
}

void Diagnostics::append_new(const Diagnostics& other) {
  for (const Diagnostic& d : other.list_) {
    const bool known = std::any_of(list_.begin(), list_.end(), [&](const Diagnostic& k) {
      return k.severity == d.severity && k.source == d.source && k.range.begin == d.range.begin &&
             k.range.end == d.range.end && k.message == d.message;
    });
    if (known) continue;
    list_.push_back(d);
    if (d.severity == Severity::Error) ++error_count_;
  }
}

void Diagnostics::note(const SourceBuffer* source, SourceRange range, std::string message) {
  if (list_.empty()) return;
  list_.back().notes.push_back(Diagnostic{Severity::Note, source, range, std::move(message), {}});
}

void format_diagnostic(std::ostream& out, const Diagnostic& d) {
  if (d.source == nullptr) {
    out << "ltl2cbf: " << severity_name(d.severity) << ": " << d.message << '\n';
  } else if (d.whole_file) {
    out << (d.source->name() == "-" ? std::string("<stdin>") : d.source->name()) << ": " << severity_name(d.severity)
        << ": " << d.message << '\n';
  } else {
    const SourceBuffer& src = *d.source;
    const std::size_t begin = std::min(d.range.begin, src.text().size());
    const SourcePosition pos = src.position(begin);
    const std::string& name = src.name() == "-" ? std::string("<stdin>") : src.name();
    out << name << ':' << pos.line << ':' << pos.column << ": " << severity_name(d.severity) << ": " << d.message
        << '\n';
    const std::string_view line = src.line_text(begin);
    const std::size_t line_begin = src.line_start(begin);
    const DisplayLine shown = make_display_line(line);
    out << shown.text << '\n';
    const std::size_t first = shown.column_of_byte[std::min(begin - line_begin, line.size())];
    std::size_t end = std::max(d.range.end, begin + 1);
    end = std::min(end - line_begin, line.size());
    std::size_t last = shown.column_of_byte[end];
    if (last <= first) last = first + 1;
    std::string caret(first, ' ');
    caret += '^';
    if (last > first + 1) caret.append(last - first - 1, '~');
    out << caret << '\n';
  }
  for (const Diagnostic& n : d.notes) format_diagnostic(out, n);
}

void format_diagnostics(std::ostream& out, const Diagnostics& diagnostics) {
  std::vector<const Diagnostic*> sorted;
  for (const Diagnostic& d : diagnostics.all()) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    if ((a->severity == Severity::Error) != (b->severity == Severity::Error)) return a->severity == Severity::Error;
    if (a->source != b->source) return false;
    return a->range.begin < b->range.begin;
  });
  for (const Diagnostic* d : sorted) format_diagnostic(out, *d);
}

std::string format_diagnostics(const Diagnostics& diagnostics) {
  std::ostringstream s;
  format_diagnostics(s, diagnostics);
  return s.str();
}

}  // namespace ltl2cbf
