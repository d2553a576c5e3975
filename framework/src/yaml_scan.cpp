// The first pass over an architecture file: yaml-cpp's parser as events, nothing built.
// Building first (YAML::Load) would cost about 450 bytes per node before any limit could
// be checked — a 16 MiB flat list is 5.6 million nodes, 2.5 GB — so the limits are checked
// here, on the events, and the pass stops at the first one hit. Aliases count as what they
// expand to (the loader walks them as copies): an alias bomb is stopped by the node limit,
// an alias inside its own anchor by the depth limit.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "architecture_internal.hpp"

namespace mindgraph::detail {
namespace {

/// Thrown by the handler to stop the parser (not a YAML::Exception: never a syntax error).
struct LimitHit {};

std::string with_commas(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

class LimitCounter : public YAML::EventHandler {
 public:
  LimitCounter(const std::string& path, Diagnostics& problems)
      : path_(path), problems_(problems) {}

  std::vector<YAML::Mark> starts;
  bool counting = true;  // the first document only

  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override { counting = false; }
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (!counting) return;
    if (anchor >= anchors_.size() || !anchors_[anchor].closed) {
      // Its anchor is still open: the alias is inside the node it names.
      fail(mark, "nesting deeper than " + std::to_string(kMaxDepth) +
                     " levels (or an alias that contains itself: this one is inside its anchor)",
           "a shallower document, and no alias inside the node it names");
    }
    const Anchored& a = anchors_[anchor];
    if (static_cast<int>(open_.size()) + a.depth > kMaxDepth)
      fail(mark, "nesting deeper than " + std::to_string(kMaxDepth) +
                     " levels (counting what this alias expands to)",
           "a shallower document");
    expanded_ += a.nodes;
    add(mark, a.nodes, true);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Anchored {
    std::size_t nodes = 1;
    int depth = 0;  // levels below the anchored node
    bool closed = false;
  };
  struct Open {
    std::size_t nodes_before;
    int deepest;  // deepest level reached inside, absolute
    YAML::anchor_t anchor;
  };

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (!counting) return;
    check_depth(mark, static_cast<int>(open_.size()));
    add(mark, 1, false);
    if (anchor != YAML::NullAnchor) anchored(anchor) = {1, 0, true};
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (!counting) return;
    const int depth = static_cast<int>(open_.size());
    check_depth(mark, depth);
    add(mark, 1, false);
    open_.push_back({nodes_ - 1, depth, anchor});
    if (anchor != YAML::NullAnchor) anchored(anchor) = {1, 0, false};
  }
  void close() {
    if (!counting || open_.empty()) return;
    const Open o = open_.back();
    open_.pop_back();
    const int depth = static_cast<int>(open_.size());  // the closed node's own level
    if (!open_.empty()) open_.back().deepest = std::max(open_.back().deepest, o.deepest);
    if (o.anchor != YAML::NullAnchor)
      anchored(o.anchor) = {nodes_ - o.nodes_before, o.deepest - depth, true};
  }
  Anchored& anchored(YAML::anchor_t anchor) {
    if (anchor >= anchors_.size()) anchors_.resize(anchor + 1);
    return anchors_[anchor];
  }
  void check_depth(const YAML::Mark& mark, int depth) {
    if (!open_.empty()) open_.back().deepest = std::max(open_.back().deepest, depth);
    if (depth > kMaxDepth)
      fail(mark, "nesting deeper than " + std::to_string(kMaxDepth) + " levels",
           "a shallower document (architecture files nest a few levels)");
  }
  void add(const YAML::Mark& mark, std::size_t n, bool alias) {
    nodes_ = n > kMaxNodes || nodes_ > kMaxNodes - n ? kMaxNodes + 1 : nodes_ + n;
    if (nodes_ <= kMaxNodes) return;
    if (alias || expanded_ > 0)
      fail(mark,
           "the document expands to more than " + with_commas(kMaxNodes) +
               " nodes through its aliases (limit of nodes: keys, values and list items, "
               "each alias counted as what it repeats)",
           "fewer aliases of large nodes, or a smaller document");
    fail(mark,
         "the document has more than " + with_commas(kMaxNodes) +
             " nodes (limit of nodes: keys, values and list items)",
         "a smaller architecture file");
  }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message,
                         const std::string& expected) {
    problems_.error({path_, mark.line >= 0 ? mark.line + 1 : 0,
                     mark.column >= 0 ? mark.column + 1 : 0, ""},
                    message, expected);
    throw LimitHit{};
  }

  const std::string& path_;
  Diagnostics& problems_;
  std::size_t nodes_ = 0;
  std::size_t expanded_ = 0;  // nodes that aliases added
  std::vector<Open> open_;
  std::vector<Anchored> anchors_;  // by yaml-cpp's anchor number (from 1, per document)
};

}  // namespace

TextSummary summarize_text(const std::string& text) {
  TextSummary r;
  std::size_t separators = 0;
  int depth = 0, line = 0, column = 0;
  bool in_comment = false, content_seen = false, line_start = true;
  char quote = 0;     // '\'' or '"' inside a quoted scalar
  char previous = ' ';  // the last character that is not a space, on this line (' ' at start)
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // The bound counts every character that can introduce a node, wherever it is (in a
    // quoted scalar or a comment too: an overcount keeps it a bound). Every node but the
    // root follows one; a flow mapping's implicit null values ({a, b}) make it two per.
    switch (c) {
      case ',': case ':': case '-': case '?': case '[': case '{': case '\n': ++separators; break;
      case '*': r.has_alias_mark = true; break;
      default: break;
    }
    if (line_start && (text.compare(i, 3, "---") == 0 || text.compare(i, 3, "...") == 0) &&
        (i + 3 == text.size() || std::isspace(static_cast<unsigned char>(text[i + 3])))) {
      if (content_seen) r.more_documents = true;
    }
    line_start = false;
    if (c == '\n') {
      ++line;
      column = 0;
      in_comment = false;
      line_start = true;
      previous = ' ';
      continue;
    }
    ++column;
    if (in_comment) continue;
    if (c != ' ' && c != '\t' && c != '\r' && c != '#') content_seen = true;
    if (quote == '"') {
      if (c == '\\') ++i, ++column;
      else if (c == '"') quote = 0;
      continue;
    }
    if (quote == '\'') {
      if (c == '\'') {
        if (i + 1 < text.size() && text[i + 1] == '\'') ++i, ++column;  // '' is a quote
        else quote = 0;
      }
      continue;
    }
    const bool after_separator = previous == ' ' || previous == '[' || previous == '{' ||
                                 previous == ',' || previous == ':' || previous == '-' ||
                                 previous == '?';
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t')) {
      in_comment = true;
    } else if ((c == '"' || c == '\'') && after_separator) {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > r.flow_depth) {
        r.flow_depth = depth;
        if (depth == kMaxFlowDepthScanned + 1) {  // where the limit was passed
          r.deepest.line = line;
          r.deepest.column = column - 1;
          r.deepest.pos = static_cast<int>(i);
        }
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    if (c != ' ' && c != '\t') previous = c;
  }
  r.node_bound = 2 * separators + 2;
  return r;
}

YamlScan scan_yaml(const std::string& text, const std::string& path, Diagnostics& problems) {
  YamlScan r;
  LimitCounter counter(path, problems);
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  try {
    // The first document with the limits; the next two only to count them (and report
    // their syntax errors), as a second document is an error anyway.
    while (counter.starts.size() < 3 && parser.HandleNextDocument(counter)) {
      counter.counting = false;
      const auto n = counter.starts.size();
      if (n >= 2 && counter.starts[n - 1].pos <= counter.starts[n - 2].pos) {
        r.stuck = true;  // no progress: the parser cannot read this input
        break;
      }
    }
  } catch (const LimitHit&) {
    r.limited = true;
  }
  r.document_starts = std::move(counter.starts);
  return r;
}

}  // namespace mindgraph::detail
