#include "xml_document.hpp"

#include "input_error.hpp"
#include "text_file.hpp"

#include <libxml/SAX2.h>
#include <libxml/parser.h>

#include <charconv>
#include <cmath>

namespace propload {

namespace {

// Entity declarations stop the parse: the inputs need none, and a few kilobytes of them can
// expand to gigabytes (libxml2 substitutes entities in attribute values while it parses).
struct EntityRefusal {
    long line = 0; // of the first declaration; 0 when there is none
};

void refuse_entity(void* context, const xmlChar*, int, const xmlChar*, const xmlChar*, xmlChar*) {
    auto* parser = static_cast<xmlParserCtxtPtr>(context);
    auto* refusal = static_cast<EntityRefusal*>(parser->_private);
    if (refusal->line == 0) refusal->line = xmlSAX2GetLineNumber(context);
    xmlStopParser(parser);
}

struct ParserDeleter {
    void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

} // namespace

XmlDocument::XmlDocument(const std::string& path, const char* root_name, const char* what)
    : XmlDocument(path, read_text_file(path, what), root_name, what) {}

XmlDocument XmlDocument::from_text(const std::string& label, std::string text,
                                   const char* root_name) {
    return XmlDocument(label, std::move(text), root_name, "XML text");
}

XmlDocument::XmlDocument(std::string label, std::string text, const char* root_name,
                         const char* what)
    : path_(std::move(label)), text_(std::move(text)) {
    const std::unique_ptr<xmlParserCtxt, ParserDeleter> parser(xmlNewParserCtxt());
    if (!parser) throw InputError(located(path_, 0, "cannot start the XML parser"));
    EntityRefusal refusal;
    parser->_private = &refusal;
    parser->sax->entityDecl = refuse_entity;
    // No XML_PARSE_NOENT (no substitution into the tree) and no XML_PARSE_HUGE (libxml2's own
    // limits on depth, text and amplification stay on).
    doc_.reset(xmlCtxtReadMemory(parser.get(), text_.data(), static_cast<int>(text_.size()),
                                 path_.c_str(), nullptr,
                                 XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
    if (refusal.line > 0) {
        doc_.reset();
        throw InputError(located(path_, refusal.line,
                                 std::string("entity declarations are not allowed in a ") + what));
    }
    if (!doc_) {
        const xmlError* error = xmlCtxtGetLastError(parser.get());
        std::string message = error && error->message ? error->message : "not well-formed XML";
        while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
            message.pop_back();
        throw InputError(located(path_, error ? error->line : 0, "malformed XML: " + message));
    }
    root_ = xmlDocGetRootElement(doc_.get());
    if (!root_ || name_of(root_) != root_name)
        fail(root_, std::string("root element must be <") + root_name + ">");
}

std::string XmlDocument::name_of(const xmlNode* node) {
    return reinterpret_cast<const char*>(node->name);
}
long XmlDocument::line_of(const xmlNode* node) {
    return node ? xmlGetLineNo(node) : 0;
}

void XmlDocument::fail(const xmlNode* node, const std::string& what) const {
    throw InputError(located(path_, line_of(node), what));
}

std::vector<const xmlNode*> XmlDocument::children(const xmlNode* parent) const {
    std::vector<const xmlNode*> out;
    for (const xmlNode* n = parent->children; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE) out.push_back(n);
    }
    return out;
}

const xmlNode* XmlDocument::optional_child(const xmlNode* parent, const char* name) const {
    const xmlNode* found = nullptr;
    for (const xmlNode* n : children(parent)) {
        if (name_of(n) != name) continue;
        if (found) fail(n, std::string("element <") + name + "> appears twice");
        found = n;
    }
    return found;
}

const xmlNode* XmlDocument::child(const xmlNode* parent, const char* name) const {
    const xmlNode* found = optional_child(parent, name);
    if (!found)
        fail(parent, std::string("missing element <") + name + "> in <" + name_of(parent) + ">");
    return found;
}

bool XmlDocument::has_attribute(const xmlNode* node, const char* name) const {
    return xmlHasProp(node, BAD_CAST name) != nullptr;
}

std::string XmlDocument::attribute(const xmlNode* node, const char* name,
                                   const char* fallback) const {
    xmlChar* value = xmlGetProp(node, BAD_CAST name);
    if (!value) {
        if (fallback) return fallback;
        fail(node, "<" + name_of(node) + ">: missing attribute '" + name + "'");
    }
    std::string s(reinterpret_cast<const char*>(value));
    xmlFree(value);
    return s;
}

double XmlDocument::number(const xmlNode* node, const char* name) const {
    const std::string text = attribute(node, name);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
        fail(node, "<" + name_of(node) + ">: attribute '" + name + "' = '" + excerpt(text) +
                       "' is not a finite number");
    }
    return value;
}

std::string XmlDocument::content(const xmlNode* node) const {
    xmlChar* content = xmlNodeGetContent(node);
    std::string text = content ? reinterpret_cast<const char*>(content) : "";
    xmlFree(content);
    return text;
}

} // namespace propload
