#include "xml_document.hpp"

#include "input_error.hpp"
#include "text_file.hpp"

#include <expat.h>

#include <charconv>
#include <climits>
#include <cmath>
#include <memory>

namespace propload {

namespace {

// Deeper nesting is refused: the inputs need four levels.
constexpr std::size_t max_element_depth = 256;

// What the expat callbacks build: the elements in document order and the stack of open ones.
// The first problem found stops the parse; the events expat still reports after it (the end of
// an empty element refused at its start) are ignored.
struct TreeBuilder {
    XML_Parser parser = nullptr;
    std::deque<XmlElement>* elements = nullptr;
    const char* what = nullptr; // the kind of file, for messages
    std::vector<XmlElement*> open;
    std::string problem;
    long problem_line = 0;

    void stop(const std::string& message) {
        if (problem.empty()) {
            problem = message;
            problem_line = static_cast<long>(XML_GetCurrentLineNumber(parser));
        }
        XML_StopParser(parser, XML_FALSE);
    }
};

void start_element(void* data, const XML_Char* name, const XML_Char** attributes) {
    auto* builder = static_cast<TreeBuilder*>(data);
    if (builder->open.size() >= max_element_depth) {
        builder->stop("elements nested deeper than " + std::to_string(max_element_depth));
        return;
    }
    XmlElement& element = builder->elements->emplace_back();
    element.name = name;
    element.line = static_cast<long>(XML_GetCurrentLineNumber(builder->parser));
    for (const XML_Char** a = attributes; a[0]; a += 2)
        element.attributes.emplace_back(a[0], a[1]);
    if (!builder->open.empty()) builder->open.back()->children.push_back(&element);
    builder->open.push_back(&element);
}

void end_element(void* data, const XML_Char*) {
    auto* builder = static_cast<TreeBuilder*>(data);
    if (builder->problem.empty()) builder->open.pop_back();
}

void character_data(void* data, const XML_Char* text, int length) {
    auto* builder = static_cast<TreeBuilder*>(data);
    if (builder->problem.empty() && !builder->open.empty())
        builder->open.back()->text.append(text, static_cast<std::size_t>(length));
}

// Entity declarations stop the parse: the inputs need none, and a few kilobytes of them can
// expand to gigabytes.
void refuse_entity(void* data, const XML_Char*, int, const XML_Char*, int, const XML_Char*,
                   const XML_Char*, const XML_Char*, const XML_Char*) {
    auto* builder = static_cast<TreeBuilder*>(data);
    builder->stop(std::string("entity declarations are not allowed in a ") + builder->what);
}

struct ParserDeleter {
    void operator()(XML_ParserStruct* p) const { XML_ParserFree(p); }
};

// expat's description of a malformed document, with the element left open when a closing tag
// does not match it.
std::string malformed_message(const TreeBuilder& builder) {
    const XML_Error code = XML_GetErrorCode(builder.parser);
    std::string message = XML_ErrorString(code);
    if (code == XML_ERROR_TAG_MISMATCH && !builder.open.empty()) {
        const XmlElement& open = *builder.open.back();
        message += ": <" + open.name + "> of line " + std::to_string(open.line) +
                   " is closed by another name";
    }
    return message;
}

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
    if (text_.size() > INT_MAX) throw InputError(located(path_, 0, "XML text too large"));
    const std::unique_ptr<XML_ParserStruct, ParserDeleter> parser(XML_ParserCreate(nullptr));
    if (!parser) throw InputError(located(path_, 0, "cannot start the XML parser"));
    TreeBuilder builder{parser.get(), &elements_, what, {}, {}, 0};
    XML_SetUserData(parser.get(), &builder);
    XML_SetElementHandler(parser.get(), start_element, end_element);
    XML_SetCharacterDataHandler(parser.get(), character_data);
    XML_SetEntityDeclHandler(parser.get(), refuse_entity);
    const XML_Status status =
        XML_Parse(parser.get(), text_.data(), static_cast<int>(text_.size()), XML_TRUE);
    if (!builder.problem.empty())
        throw InputError(located(path_, builder.problem_line, builder.problem));
    if (status != XML_STATUS_OK) {
        throw InputError(located(path_, static_cast<long>(XML_GetCurrentLineNumber(parser.get())),
                                 "malformed XML: " + malformed_message(builder)));
    }
    if (elements_.front().name != root_name)
        fail(root(), std::string("root element must be <") + root_name + ">");
}

void XmlDocument::fail(const XmlElement* node, const std::string& what) const {
    throw InputError(located(path_, line_of(node), what));
}

const XmlElement* XmlDocument::optional_child(const XmlElement* parent, const char* name) const {
    const XmlElement* found = nullptr;
    for (const XmlElement* n : parent->children) {
        if (n->name != name) continue;
        if (found) fail(n, std::string("element <") + name + "> appears twice");
        found = n;
    }
    return found;
}

const XmlElement* XmlDocument::child(const XmlElement* parent, const char* name) const {
    const XmlElement* found = optional_child(parent, name);
    if (!found)
        fail(parent, std::string("missing element <") + name + "> in <" + parent->name + ">");
    return found;
}

namespace {
const std::string* find_attribute(const XmlElement* node, const char* name) {
    for (const auto& [key, value] : node->attributes)
        if (key == name) return &value;
    return nullptr;
}
} // namespace

bool XmlDocument::has_attribute(const XmlElement* node, const char* name) const {
    return find_attribute(node, name) != nullptr;
}

std::string XmlDocument::attribute(const XmlElement* node, const char* name,
                                   const char* fallback) const {
    if (const std::string* value = find_attribute(node, name)) return *value;
    if (!fallback) fail(node, "<" + node->name + ">: missing attribute '" + name + "'");
    return fallback;
}

double XmlDocument::number(const XmlElement* node, const char* name) const {
    const std::string text = attribute(node, name);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
        fail(node, "<" + node->name + ">: attribute '" + name + "' = '" + excerpt(text) +
                       "' is not a finite number");
    }
    return value;
}

} // namespace propload
