#pragma once
// A parsed XML input file (expat) with accessors whose errors name the file, the line and the
// element or attribute: shared by the case-file and grid-spec readers.
#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace propload {

// One element: its name, attributes, child elements and the character data directly inside it.
struct XmlElement {
    std::string name;
    long line = 0; // of its start tag
    std::vector<std::pair<std::string, std::string>> attributes;
    std::vector<const XmlElement*> children;
    std::string text;
};

class XmlDocument {
  public:
    // Throws InputError: unreadable file, malformed XML (with the line), or another root element.
    XmlDocument(const std::string& path, const char* root_name, const char* what);
    // XML held in memory (e.g. a case file stored in a table); label stands for the path in
    // messages.
    static XmlDocument from_text(const std::string& label, std::string text, const char* root_name);
    // Move-only: the elements point at one another.
    XmlDocument(XmlDocument&&) = default;
    XmlDocument& operator=(XmlDocument&&) = default;
    XmlDocument(const XmlDocument&) = delete;
    XmlDocument& operator=(const XmlDocument&) = delete;

    const std::string& path() const { return path_; }
    const std::string& text() const { return text_; }
    const XmlElement* root() const { return &elements_.front(); }

    [[noreturn]] void fail(const XmlElement* node, const std::string& what) const;
    // The only child element of that name (error when missing, or repeated).
    const XmlElement* child(const XmlElement* parent, const char* name) const;
    const XmlElement* optional_child(const XmlElement* parent, const char* name) const;
    const std::vector<const XmlElement*>& children(const XmlElement* parent) const {
        return parent->children;
    }
    // The attribute's value; fallback when given and absent, else an error.
    std::string attribute(const XmlElement* node, const char* name,
                          const char* fallback = nullptr) const;
    bool has_attribute(const XmlElement* node, const char* name) const;
    double number(const XmlElement* node, const char* name) const; // finite number
    const std::string& content(const XmlElement* node) const { return node->text; }
    static const std::string& name_of(const XmlElement* node) { return node->name; }
    static long line_of(const XmlElement* node) { return node ? node->line : 0; }

  private:
    XmlDocument(std::string label, std::string text, const char* root_name, const char* what);
    std::string path_, text_;
    std::deque<XmlElement> elements_; // in document order, the root first; stable addresses
};

} // namespace propload
