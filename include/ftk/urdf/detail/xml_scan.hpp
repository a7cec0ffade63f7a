// A forgiving scan of XML start tags with their line and column. urdfdom reports no positions,
// so ftk finds `<joint name="...">` (and the other elements its errors name) in the text itself.
// The scan never throws: on malformed text it returns what it has read so far.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ftk::urdf::detail {

struct XmlElement {
  std::string name;
  int line = 0;    ///< 1-based position of the '<'
  int column = 0;  ///< 1-based byte column of the '<'
  int depth = 0;   ///< 0 for the document element
  int parent = -1; ///< index into the scan result, -1 for the document element
  std::vector<std::pair<std::string, std::string>> attributes;

  const std::string* attribute(std::string_view key) const {
    for (const auto& kv : attributes)
      if (kv.first == key) return &kv.second;
    return nullptr;
  }
};

/// Line and column (1-based) of byte offset `pos` in `text`.
inline std::pair<int, int> line_column(std::string_view text, std::size_t pos) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return {line, static_cast<int>(pos - line_start) + 1};
}

inline std::string decode_xml_entities(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static constexpr std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool done = false;
    for (const auto& [entity, c] : kEntities)
      if (s.substr(i, entity.size()) == entity) {
        out += c;
        i += entity.size() - 1;
        done = true;
        break;
      }
    if (!done) out += '&';
  }
  return out;
}

/// Every start tag of the document in order, with nesting, skipping comments, CDATA,
/// processing instructions and declarations.
inline std::vector<XmlElement> scan_xml(std::string_view text) {
  std::vector<XmlElement> elements;
  std::vector<int> open;  // stack of indices of unclosed elements
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  const auto is_name_end = [&](char c) { return is_space(c) || c == '>' || c == '/' || c == '='; };
  // Line bookkeeping is incremental so that the scan stays linear.
  int line = 1;
  std::size_t line_start = 0, counted = 0;
  const auto position = [&](std::size_t pos) {
    for (; counted < pos; ++counted)
      if (text[counted] == '\n') {
        ++line;
        line_start = counted + 1;
      }
    return std::pair<int, int>(line, static_cast<int>(pos - line_start) + 1);
  };
  const auto skip_past = [&](std::size_t from, std::string_view end) {
    const std::size_t e = text.find(end, from);
    return e == std::string_view::npos ? text.size() : e + end.size();
  };

  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string_view::npos) break;
    const std::string_view rest = text.substr(lt);
    if (rest.substr(0, 4) == "<!--") {
      i = skip_past(lt + 4, "-->");
    } else if (rest.substr(0, 9) == "<![CDATA[") {
      i = skip_past(lt + 9, "]]>");
    } else if (rest.substr(0, 2) == "<?") {
      i = skip_past(lt + 2, "?>");
    } else if (rest.substr(0, 2) == "<!") {
      i = skip_past(lt + 2, ">");
    } else if (rest.substr(0, 2) == "</") {
      std::size_t j = lt + 2;
      while (j < text.size() && !is_name_end(text[j])) ++j;
      const std::string_view name = text.substr(lt + 2, j - lt - 2);
      // Pop to the matching element (tolerates unclosed children).
      for (int k = static_cast<int>(open.size()) - 1; k >= 0; --k)
        if (elements[open[k]].name == name) {
          open.resize(k);
          break;
        }
      i = skip_past(j, ">");
    } else {
      XmlElement el;
      std::tie(el.line, el.column) = position(lt);
      std::size_t j = lt + 1;
      while (j < text.size() && !is_name_end(text[j])) ++j;
      el.name = std::string(text.substr(lt + 1, j - lt - 1));
      el.depth = static_cast<int>(open.size());
      el.parent = open.empty() ? -1 : open.back();
      bool self_closing = false;
      while (j < text.size()) {
        while (j < text.size() && is_space(text[j])) ++j;
        if (j >= text.size()) break;
        if (text[j] == '>') {
          ++j;
          break;
        }
        if (text[j] == '/') {
          self_closing = true;
          ++j;
          continue;
        }
        const std::size_t key_start = j;
        while (j < text.size() && !is_name_end(text[j])) ++j;
        std::string key(text.substr(key_start, j - key_start));
        while (j < text.size() && is_space(text[j])) ++j;
        if (j < text.size() && text[j] == '=') {
          ++j;
          while (j < text.size() && is_space(text[j])) ++j;
          if (j < text.size() && (text[j] == '"' || text[j] == '\'')) {
            const char quote = text[j];
            const std::size_t v0 = j + 1;
            const std::size_t v1 = text.find(quote, v0);
            const std::size_t end = v1 == std::string_view::npos ? text.size() : v1;
            el.attributes.emplace_back(std::move(key),
                                       decode_xml_entities(text.substr(v0, end - v0)));
            j = end == text.size() ? end : end + 1;
            continue;
          }
        }
        if (key.empty()) ++j;  // stray character: step over it
      }
      const int index = static_cast<int>(elements.size());
      elements.push_back(std::move(el));
      if (!self_closing) open.push_back(index);
      i = j;
    }
  }
  return elements;
}

}  // namespace ftk::urdf::detail
