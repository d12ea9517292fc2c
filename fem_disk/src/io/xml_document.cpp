#include "xml_document.h"

#include <algorithm>
#include <charconv>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem::io_detail {

const std::string* XmlElement::attribute(std::string_view attribute_name) const {
  for (const auto& [key, value] : attributes) {
    if (key == attribute_name) return &value;
  }
  return nullptr;
}

const XmlElement* XmlElement::child(std::string_view child_name) const {
  for (const XmlElement& c : children) {
    if (c.name == child_name) return &c;
  }
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::childrenNamed(std::string_view child_name) const {
  std::vector<const XmlElement*> found;
  for (const XmlElement& c : children) {
    if (c.name == child_name) found.push_back(&c);
  }
  return found;
}

int lineOfOffset(std::string_view text, std::size_t offset) {
  const std::size_t end = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

std::string escapeXml(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&apos;"; break;
      default: escaped.push_back(c);
    }
  }
  return escaped;
}

namespace {

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || c == ':';
}
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

class XmlParser {
 public:
  XmlParser(const std::string& path, std::string_view text) : path_(path), text_(text) {}

  XmlElement parseDocument() {
    skipMisc();
    if (atEnd() || text_[pos_] != '<') fail("no root element", "the file is not XML");
    XmlElement root = parseElement();
    skipMisc();
    if (!atEnd()) fail("content after the root element", "remove it");
    return root;
  }

 private:
  bool atEnd() const { return pos_ >= text_.size(); }
  bool startsWith(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }

  // Line numbers are counted incrementally: the parser only moves forward.
  int currentLine() {
    for (; counted_ < pos_ && counted_ < text_.size(); ++counted_) {
      if (text_[counted_] == '\n') ++line_;
    }
    return line_;
  }

  [[noreturn]] void fail(const std::string& problem, const std::string& fix) {
    throw InputError(path_ + ":" + std::to_string(currentLine()), "malformed XML: " + problem, fix);
  }

  void skipPast(std::string_view terminator, const char* construct) {
    const std::size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos) {
      fail(std::string("the file ends inside ") + construct + " (truncated?)",
           "re-export the complete file");
    }
    pos_ = end + terminator.size();
  }

  // White space, comments, processing instructions and a DOCTYPE outside the root element.
  void skipMisc() {
    while (!atEnd()) {
      if (isSpace(text_[pos_])) {
        ++pos_;
      } else if (startsWith("<?")) {
        skipPast("?>", "a processing instruction");
      } else if (startsWith("<!--")) {
        skipPast("-->", "a comment");
      } else if (startsWith("<!DOCTYPE")) {
        skipPast(">", "a DOCTYPE");
      } else {
        return;
      }
    }
  }

  std::string parseName() {
    const std::size_t start = pos_;
    while (!atEnd() && isNameChar(text_[pos_])) ++pos_;
    if (pos_ == start) fail("expected a name", "check the tag");
    return std::string(text_.substr(start, pos_ - start));
  }

  void skipSpace() {
    while (!atEnd() && isSpace(text_[pos_])) ++pos_;
  }

  // Appends `raw` to `out` with the predefined entities and character references decoded.
  void appendDecoded(std::string_view raw, std::string& out) {
    std::size_t i = 0;
    while (i < raw.size()) {
      const std::size_t amp = raw.find('&', i);
      if (amp == std::string_view::npos) {
        out.append(raw.substr(i));
        return;
      }
      out.append(raw.substr(i, amp - i));
      const std::size_t semicolon = raw.find(';', amp);
      if (semicolon == std::string_view::npos) fail("'&' without ';'", "write &amp; for '&'");
      const std::string_view entity = raw.substr(amp + 1, semicolon - amp - 1);
      if (entity == "amp") out.push_back('&');
      else if (entity == "lt") out.push_back('<');
      else if (entity == "gt") out.push_back('>');
      else if (entity == "quot") out.push_back('"');
      else if (entity == "apos") out.push_back('\'');
      else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x';
        const std::string_view digits = entity.substr(hex ? 2 : 1);
        unsigned long code = 0;
        const auto [end, ec] =
            std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
        if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() ||
            code == 0 || code >= 0x80) {
          fail("unsupported character reference &" + std::string(entity) + ";",
               "use ASCII characters");
        }
        out.push_back(static_cast<char>(code));
      } else {
        fail("unknown entity &" + std::string(entity) + ";", "write &amp; for '&'");
      }
      i = semicolon + 1;
    }
  }

  XmlElement parseElement() {
    XmlElement element;
    element.line = currentLine();
    ++pos_;  // '<'
    element.name = parseName();
    while (true) {
      skipSpace();
      if (atEnd()) fail("the file ends inside the tag <" + element.name + "> (truncated?)",
                        "re-export the complete file");
      if (text_[pos_] == '/') {
        if (!startsWith("/>")) fail("expected '/>'", "check the tag <" + element.name + ">");
        pos_ += 2;
        return element;
      }
      if (text_[pos_] == '>') {
        ++pos_;
        break;
      }
      std::string key = parseName();
      skipSpace();
      if (atEnd() || text_[pos_] != '=') fail("attribute " + key + " without '='", "write key=\"value\"");
      ++pos_;
      skipSpace();
      if (atEnd() || (text_[pos_] != '"' && text_[pos_] != '\'')) {
        fail("attribute " + key + " value is not quoted", "write key=\"value\"");
      }
      const char quote = text_[pos_++];
      const std::size_t end = text_.find(quote, pos_);
      if (end == std::string_view::npos) fail("unterminated attribute value", "close the quote");
      std::string value;
      appendDecoded(text_.substr(pos_, end - pos_), value);
      pos_ = end + 1;
      element.attributes.emplace_back(std::move(key), std::move(value));
    }
    // Content: character data, children, comments, CDATA, until the matching end tag.
    while (true) {
      if (atEnd()) {
        fail("the file ends before </" + element.name + "> (truncated?)",
             "re-export the complete file");
      }
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string_view::npos) {
        pos_ = text_.size();
        continue;
      }
      if (lt > pos_) appendDecoded(text_.substr(pos_, lt - pos_), element.text);
      pos_ = lt;
      if (startsWith("</")) {
        pos_ += 2;
        const std::string closing = parseName();
        if (closing != element.name) {
          fail("</" + closing + "> closes <" + element.name + "> opened at line " +
                   std::to_string(element.line),
               "balance the tags");
        }
        skipSpace();
        if (atEnd() || text_[pos_] != '>') fail("expected '>'", "check the end tag");
        ++pos_;
        return element;
      }
      if (startsWith("<!--")) {
        skipPast("-->", "a comment");
      } else if (startsWith("<![CDATA[")) {
        const std::size_t start = pos_ + 9;
        skipPast("]]>", "a CDATA section");
        element.text.append(text_.substr(start, pos_ - 3 - start));
      } else if (startsWith("<?")) {
        skipPast("?>", "a processing instruction");
      } else {
        element.children.push_back(parseElement());
      }
    }
  }

  const std::string& path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t counted_ = 0;
  int line_ = 1;
};

}  // namespace

XmlElement parseXml(const std::string& path, std::string_view text) {
  return XmlParser(path, text).parseDocument();
}

}  // namespace jawsim::fem::io_detail
