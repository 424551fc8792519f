#pragma once
// A parsed XML input file (libxml2) with accessors whose errors name the file, the line and the
// element or attribute: shared by the case-file and grid-spec readers.
#include <libxml/tree.h>

#include <memory>
#include <string>
#include <vector>

namespace propload {

class XmlDocument {
  public:
    // Throws InputError: unreadable file, malformed XML (with the line), or another root element.
    XmlDocument(const std::string& path, const char* root_name, const char* what);
    // XML held in memory (e.g. a case file stored in a table); label stands for the path in
    // messages.
    static XmlDocument from_text(const std::string& label, std::string text, const char* root_name);

    const std::string& path() const { return path_; }
    const std::string& text() const { return text_; }
    const xmlNode* root() const { return root_; }

    [[noreturn]] void fail(const xmlNode* node, const std::string& what) const;
    // The only child element of that name (error when missing, or repeated).
    const xmlNode* child(const xmlNode* parent, const char* name) const;
    const xmlNode* optional_child(const xmlNode* parent, const char* name) const;
    std::vector<const xmlNode*> children(const xmlNode* parent) const; // all child elements
    // The attribute's value; fallback when given and absent, else an error.
    std::string attribute(const xmlNode* node, const char* name,
                          const char* fallback = nullptr) const;
    bool has_attribute(const xmlNode* node, const char* name) const;
    double number(const xmlNode* node, const char* name) const; // finite number
    std::string content(const xmlNode* node) const;
    static std::string name_of(const xmlNode* node);
    static long line_of(const xmlNode* node);

  private:
    XmlDocument(std::string label, std::string text, const char* root_name, const char* what);
    struct Deleter {
        void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
    };
    std::string path_, text_;
    std::unique_ptr<xmlDoc, Deleter> doc_;
    const xmlNode* root_ = nullptr;
};

} // namespace propload
