// Parsing the writers' XML back with libxml2, a real parser: a document that is not well-formed
// fails to load, and XPath queries read the values back.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

namespace zermelo::core::export_test {

struct XmlDocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
using XmlDoc = std::unique_ptr<xmlDoc, XmlDocDeleter>;

// nullptr unless `text` is well-formed XML. No network, no entity substitution, errors silenced.
inline XmlDoc ParseXml(const std::string& text) {
  return XmlDoc(xmlReadMemory(text.data(), static_cast<int>(text.size()), "export.xml", "UTF-8",
                              XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING));
}

// The string value of every node `xpath` selects; the prefix `p` is bound to `ns`.
inline std::vector<std::string> XPathStrings(xmlDoc* doc, const std::string& ns,
                                             const std::string& xpath) {
  std::vector<std::string> out;
  xmlXPathContext* ctx = xmlXPathNewContext(doc);
  xmlXPathRegisterNs(ctx, reinterpret_cast<const xmlChar*>("p"),
                     reinterpret_cast<const xmlChar*>(ns.c_str()));
  xmlXPathObject* result =
      xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), ctx);
  if (result != nullptr && result->nodesetval != nullptr) {
    for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
      xmlChar* value = xmlNodeGetContent(result->nodesetval->nodeTab[i]);
      out.emplace_back(value != nullptr ? reinterpret_cast<const char*>(value) : "");
      xmlFree(value);
    }
  }
  xmlXPathFreeObject(result);
  xmlXPathFreeContext(ctx);
  return out;
}

}  // namespace zermelo::core::export_test
