// SPDX-License-Identifier: Apache-2.0
// xsdcheck: xerces-c's validating SAX2 parse of a plan against an XSD and
// nothing else (a handler that only counts errors), the yardstick that
// scripts/bench.sh sets `biimaps lint` beside: what validation alone costs
// in a whole process, with the reader configured as biimaps' front end
// configures it (compiler/xerces_reader.cc), grammar loaded from a file.
//
//   xsdcheck [--no-content-handler] SCHEMA.xsd PLAN.xml
//                                    exit 0: valid; 1: invalid; 2: usage/IO
//
// With --no-content-handler only the error handler is set, as the front
// end's validator beside the build sets it (ValidateOnly): SAX2 then
// builds no attribute lists, which is the validating parse alone.
#include <cstdio>
#include <cstring>
#include <memory>
#include <xercesc/framework/LocalFileInputSource.hpp>
#include <xercesc/sax/SAXParseException.hpp>
#include <xercesc/sax2/DefaultHandler.hpp>
#include <xercesc/sax2/SAX2XMLReader.hpp>
#include <xercesc/sax2/XMLReaderFactory.hpp>
#include <xercesc/util/PlatformUtils.hpp>
#include <xercesc/util/XMLString.hpp>

namespace xc = xercesc;

namespace {

class CountingHandler : public xc::DefaultHandler {
 public:
  void error(const xc::SAXParseException& e) override { Report(e); }
  void fatalError(const xc::SAXParseException& e) override { Report(e); }
  [[nodiscard]] unsigned errors() const { return errors_; }

 private:
  void Report(const xc::SAXParseException& e) {
    if (errors_++ == 0) {
      char* text = xc::XMLString::transcode(e.getMessage());
      std::fprintf(stderr, "xsdcheck: line %llu: %s\n",
                   static_cast<unsigned long long>(e.getLineNumber()), text);
      xc::XMLString::release(&text);
    }
  }
  unsigned errors_ = 0;
};

std::unique_ptr<xc::SAX2XMLReader> MakeReader() {
  std::unique_ptr<xc::SAX2XMLReader> reader(
      xc::XMLReaderFactory::createXMLReader());
  reader->setFeature(xc::XMLUni::fgSAX2CoreNameSpaces, true);
  reader->setFeature(xc::XMLUni::fgSAX2CoreValidation, true);
  reader->setFeature(xc::XMLUni::fgXercesDynamic, false);
  reader->setFeature(xc::XMLUni::fgXercesSchema, true);
  reader->setFeature(xc::XMLUni::fgXercesSchemaFullChecking, false);
  reader->setFeature(xc::XMLUni::fgXercesIdentityConstraintChecking, true);
  reader->setFeature(xc::XMLUni::fgXercesLoadSchema, false);
  reader->setFeature(xc::XMLUni::fgXercesLoadExternalDTD, false);
  reader->setFeature(xc::XMLUni::fgXercesUseCachedGrammarInParse, true);
  return reader;
}

int Check(const char* schema, const char* plan, bool content_handler) {
  auto reader = MakeReader();
  CountingHandler handler;
  if (content_handler) reader->setContentHandler(&handler);
  reader->setErrorHandler(&handler);
  XMLCh* schema_path = xc::XMLString::transcode(schema);
  XMLCh* plan_path = xc::XMLString::transcode(plan);
  const xc::LocalFileInputSource schema_source(schema_path);
  const xc::LocalFileInputSource plan_source(plan_path);
  int rc = 0;
  if (reader->loadGrammar(schema_source, xc::Grammar::SchemaGrammarType,
                          true) == nullptr ||
      handler.errors() != 0) {
    std::fprintf(stderr, "xsdcheck: cannot load %s\n", schema);
    rc = 2;
  } else {
    reader->parse(plan_source);
    rc = handler.errors() == 0 ? 0 : 1;
  }
  xc::XMLString::release(&schema_path);
  xc::XMLString::release(&plan_path);
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  const bool content_handler =
      argc != 4 || std::strcmp(argv[1], "--no-content-handler") != 0;
  if (argc != (content_handler ? 3 : 4)) {
    std::fprintf(stderr,
                 "usage: xsdcheck [--no-content-handler] SCHEMA.xsd "
                 "PLAN.xml\n");
    return 2;
  }
  xc::XMLPlatformUtils::Initialize();
  int rc = 2;
  try {
    rc = Check(argv[argc - 2], argv[argc - 1], content_handler);
  } catch (const xc::XMLException& e) {
    char* text = xc::XMLString::transcode(e.getMessage());
    std::fprintf(stderr, "xsdcheck: %s\n", text);
    xc::XMLString::release(&text);
  }
  xc::XMLPlatformUtils::Terminate();
  return rc;
}
