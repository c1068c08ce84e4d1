// SPDX-License-Identifier: Apache-2.0
#include "compiler/xerces_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <vector>
#include <xercesc/framework/BinOutputStream.hpp>
#include <xercesc/framework/MemBufInputSource.hpp>
#include <xercesc/framework/XMLGrammarPoolImpl.hpp>
#include <xercesc/framework/XMLPScanToken.hpp>
#include <xercesc/internal/XMLScanner.hpp>
#include <xercesc/sax/InputSource.hpp>
#include <xercesc/sax/Locator.hpp>
#include <xercesc/sax/SAXParseException.hpp>
#include <xercesc/sax2/Attributes.hpp>
#include <xercesc/sax2/DefaultHandler.hpp>
#include <xercesc/sax2/SAX2XMLReader.hpp>
#include <xercesc/sax2/XMLReaderFactory.hpp>
#include <xercesc/util/BinInputStream.hpp>
#include <xercesc/util/BinMemInputStream.hpp>
#include <xercesc/util/OutOfMemoryException.hpp>
#include <xercesc/util/PlatformUtils.hpp>
#include <xercesc/util/SecurityManager.hpp>
#include <xercesc/util/XMLUni.hpp>
#include <xercesc/validators/DTD/DTDGrammar.hpp>
#include <xercesc/validators/common/Grammar.hpp>

#include "compiler/input_screen.h"

namespace biimaps {

namespace xc = XERCES_CPP_NAMESPACE;

namespace {

// Thrown from SAX callbacks to end the parse; caught by XercesReader::Run
// and ValidateOnly.
struct AbortParse {};

// Longest xerces message we pass on: a 20 MB attribute value must not
// become a 20 MB diagnostic.
constexpr size_t kMaxMessageBytes = 300;

std::string Utf8(const XMLCh* s) {
  std::string out;
  if (s != nullptr) AppendUtf16AsUtf8(s, xc::XMLString::stringLen(s), out);
  return out;
}

std::string XercesMessage(const XMLCh* message) {
  std::string text = Utf8(message);
  if (text.size() > kMaxMessageBytes) {
    size_t cut = kMaxMessageBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
      --cut;
    text.resize(cut);
    text += "...";
  }
  // Clang style: no trailing period.
  while (!text.empty() && (text.back() == '.' || text.back() == ' '))
    text.pop_back();
  return text;
}

// Whether the scanner behind `reader` has read a DOCTYPE. xerces calls
// startDTD only for a DOCTYPE with a subset or an external id; this also
// catches a bare one in any encoding xerces reads.
bool SawDoctype(xc::SAX2XMLReader& reader) {
  // A DOCTYPE declares its root element in the scanner's DTD grammar,
  // created for that reason (and only for it: elements met without a
  // DTD are faulted in with another reason).
  auto* dtd = dynamic_cast<xc::DTDGrammar*>(
      reader.getGrammar(xc::XMLUni::fgDTDEntityString));
  if (dtd == nullptr) return false;
  xc::NameIdPoolEnumerator<xc::DTDElementDecl> elements =
      dtd->getElemEnumerator();
  while (elements.hasMoreElements()) {
    if (elements.nextElement().getCreateReason() ==
        xc::XMLElementDecl::AsRootElem) {
      return true;
    }
  }
  return false;
}

}  // namespace

// SAX2 callbacks: content to the builder, errors to the sink, and every
// DTD or entity refused.
class XercesHandler : public xc::DefaultHandler {
 public:
  // `validating`: schema errors can arrive, so where children began is
  // remembered for them (see NoteChild).
  // `cancel`, if set, ends the parse at the next element once it is true.
  XercesHandler(std::string file, PositionMap& positions,
                XmlContentHandler& content, DiagnosticSink& sink,
                bool validating, const std::atomic<bool>* cancel)
      : file_(std::move(file)),
        positions_(positions),
        content_(content),
        sink_(sink),
        validating_(validating),
        cancel_(cancel) {}

  // The reader that calls this handler, asked whether it read a DOCTYPE.
  void set_reader(xc::SAX2XMLReader* reader) { reader_ = reader; }

  void setDocumentLocator(const xc::Locator* locator) override {
    locator_ = locator;
  }

  void startElement(const XMLCh* /*uri*/, const XMLCh* localname,
                    const XMLCh* /*qname*/,
                    const xc::Attributes& attrs) override {
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
      throw AbortParse{};
    }
    SourceLoc end = Here();
    TagSite site(positions_, end);
    name_.clear();
    AppendUtf16AsUtf8(localname, xc::XMLString::stringLen(localname), name_);
    LoadAttributes(attrs);
    if (validating_) NoteChild(name_, site.loc());
    if (!root_seen_ && reader_ != nullptr && SawDoctype(*reader_)) {
      // A DOCTYPE the prolog scan did not see (an encoding it does not
      // read): at the root, where xerces has read it by now.
      Refuse(DoctypeLoc(site.loc()), "a DOCTYPE declaration");
    }
    std::vector<Diagnostic> before_root;
    if (!root_seen_) before_root.swap(pending_);
    const bool go_on = content_.StartElement(name_, attributes_, site);
    if (!root_seen_) {
      root_seen_ = true;
      // Errors found in the root's start tag are moot when its format is
      // one we do not read (BIM005 comes before any schema error).
      if (!content_.DropsEarlierErrors()) {
        for (Diagnostic& d : before_root) Forward(std::move(d));
      }
      for (Diagnostic& d : pending_) Forward(std::move(d));
      pending_.clear();
    }
    if (!go_on) throw AbortParse{};
  }

  void endElement(const XMLCh*, const XMLCh*, const XMLCh*) override {
    if (validating_ && open_depth_ > 0) --open_depth_;
    content_.EndElement();
  }

  void startDTD(const XMLCh*, const XMLCh*, const XMLCh*) override {
    Refuse(Back(Here(), "<!DOCTYPE"), "a DOCTYPE declaration");
  }
  void startEntity(const XMLCh* name) override {
    Refuse(Here(), fmt::format("entity '{}'", Utf8(name)));
  }
  xc::InputSource* resolveEntity(const XMLCh* const /*public_id*/,
                                 const XMLCh* const system_id) override {
    Refuse(Here(), fmt::format("the external resource '{}'", Utf8(system_id)));
    return nullptr;
  }

  void warning(const xc::SAXParseException&) override {}
  void error(const xc::SAXParseException& e) override {
    // Validity errors are found at the end of a tag; point at its '<'.
    SourceLoc at = LocOf(e);
    if (at.valid()) at = TagStart(at);
    std::string message = XercesMessage(e.getMessage());
    if (auto child = OffendingChild(message)) at = *child;
    Report(
        MakeDiagnostic<Code::kSchemaViolation>(file_, at, std::move(message)));
  }
  void fatalError(const xc::SAXParseException& e) override {
    Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
        file_, LocOf(e), XercesMessage(e.getMessage())));
    throw AbortParse{};
  }

  void Report(Diagnostic d) {
    if (d.severity == Severity::kError) ++errors_;
    if (root_seen_) {
      Forward(std::move(d));
    } else {
      pending_.push_back(std::move(d));
    }
  }
  // Flushes what was held back (a document that ended before its root).
  void FlushPending() {
    for (Diagnostic& d : pending_) Forward(std::move(d));
    pending_.clear();
  }
  [[nodiscard]] size_t errors() const { return errors_; }
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  [[nodiscard]] SourceLoc Here() const {
    if (locator_ == nullptr) return {};
    return SourceLoc{static_cast<uint32_t>(locator_->getLineNumber()),
                     static_cast<uint32_t>(locator_->getColumnNumber())};
  }
  // Where the last DOCTYPE before the root at `root` starts, when the
  // text can be searched; else the root.
  SourceLoc DoctypeLoc(SourceLoc root) {
    if (!positions_.usable() || !root.valid()) return root;
    size_t offset = positions_.OffsetOf(root);
    size_t found = positions_.text().rfind("<!DOCTYPE", offset);
    if (found == std::string_view::npos) return root;
    return positions_.LocOf(found);
  }
  // The position of the last `token` at or before `at` on its line.
  SourceLoc Back(SourceLoc at, std::string_view token) {
    if (!positions_.usable() || !at.valid()) return at;
    size_t offset = positions_.OffsetOf(at);
    size_t found = positions_.text().rfind(token, offset);
    if (found == std::string_view::npos) return at;
    std::string_view between = positions_.text().substr(found, offset - found);
    if (between.find_first_of("\r\n") != std::string_view::npos) return at;
    return positions_.LocBefore(found, at, offset);
  }
  // Where the tag that ends at `end` starts. Every error about one start
  // tag arrives at its end (80,000 unknown attributes: 80,000 errors), and
  // finding its '<' walks back over the whole tag: done once per tag.
  SourceLoc TagStart(SourceLoc end) {
    if (end != tag_end_) {
      tag_end_ = end;
      tag_start_ = TagSite(positions_, end).loc();
    }
    return tag_start_;
  }
  static SourceLoc LocOf(const xc::SAXParseException& e) {
    return SourceLoc{static_cast<uint32_t>(e.getLineNumber()),
                     static_cast<uint32_t>(e.getColumnNumber())};
  }
  void Refuse(SourceLoc at, const std::string& what) {
    Report(MakeDiagnostic<Code::kForbiddenConstruct>(file_, at, what));
    FlushPending();
    throw AbortParse{};
  }
  void Forward(Diagnostic d) { sink_.Report(std::move(d)); }

  // Content-model errors ("element 'X' is not allowed for content model")
  // arrive at the parent's end tag; they are about its child X, most
  // likely the last X it started. Each open element remembers where its
  // last child of each name began.
  void NoteChild(const std::string& name, SourceLoc loc) {
    if (open_depth_ > 0) {
      auto& kids = open_[open_depth_ - 1];
      auto it = std::find_if(kids.begin(), kids.end(), [&](const auto& kid) {
        return kid.first == name;
      });
      if (it == kids.end()) {
        kids.emplace_back(name, loc);
      } else {
        it->second = loc;
      }
    }
    // The lists of closed elements are reused, not freed.
    if (open_.size() <= open_depth_) {
      open_.emplace_back();
    } else {
      open_[open_depth_].clear();
    }
    ++open_depth_;
  }
  [[nodiscard]] std::optional<SourceLoc> OffendingChild(
      std::string_view message) const {
    constexpr std::string_view kHead = "element '";
    constexpr std::string_view kTail = "' is not allowed for content model";
    size_t tail = message.find(kTail);
    if (message.substr(0, kHead.size()) != kHead ||
        tail == std::string_view::npos || open_depth_ == 0) {
      return std::nullopt;
    }
    std::string_view name = message.substr(kHead.size(), tail - kHead.size());
    for (const auto& [kid, loc] : open_[open_depth_ - 1]) {
      if (kid == name) return loc;
    }
    return std::nullopt;
  }

  void LoadAttributes(const xc::Attributes& attrs) {
    const XMLSize_t n = attrs.getLength();
    attr_storage_.resize(n * 2);
    attributes_.clear();
    for (XMLSize_t i = 0; i < n; ++i) {
      const XMLCh* uri = attrs.getURI(i);
      if (uri != nullptr && *uri != 0) continue;  // xsi:* and other namespaces
      std::string& name = attr_storage_[i * 2];
      std::string& value = attr_storage_[i * 2 + 1];
      name.clear();
      value.clear();
      const XMLCh* local = attrs.getLocalName(i);
      const XMLCh* val = attrs.getValue(i);
      AppendUtf16AsUtf8(local, xc::XMLString::stringLen(local), name);
      AppendUtf16AsUtf8(val, xc::XMLString::stringLen(val), value);
    }
    for (XMLSize_t i = 0; i < n; ++i) {
      const XMLCh* uri = attrs.getURI(i);
      if (uri != nullptr && *uri != 0) continue;
      attributes_.push_back(
          XmlAttribute{attr_storage_[i * 2], attr_storage_[i * 2 + 1]});
    }
  }

  std::string file_;
  PositionMap& positions_;
  XmlContentHandler& content_;
  DiagnosticSink& sink_;
  const bool validating_;
  const std::atomic<bool>* cancel_;
  const xc::Locator* locator_ = nullptr;
  xc::SAX2XMLReader* reader_ = nullptr;
  bool root_seen_ = false;
  std::vector<Diagnostic> pending_;
  size_t errors_ = 0;
  // Per open element, where its last child of each name began;
  // open_[0, open_depth_) are the open elements.
  std::vector<std::vector<std::pair<std::string, SourceLoc>>> open_;
  size_t open_depth_ = 0;
  SourceLoc tag_end_;    // TagStart's last question
  SourceLoc tag_start_;  // and its answer
  std::string name_;
  std::vector<std::string> attr_storage_;
  std::vector<XmlAttribute> attributes_;
};

namespace {

// The handler of a parse that only validates: the first error of any
// kind, or any DTD or entity, ends it with a "no".
class ValidityHandler : public xc::DefaultHandler {
 public:
  void error(const xc::SAXParseException&) override { Fail(); }
  void fatalError(const xc::SAXParseException&) override { Fail(); }
  void startDTD(const XMLCh*, const XMLCh*, const XMLCh*) override { Fail(); }
  void startEntity(const XMLCh*) override { Fail(); }
  xc::InputSource* resolveEntity(const XMLCh* const,
                                 const XMLCh* const) override {
    Fail();
    return nullptr;
  }
  [[nodiscard]] bool failed() const { return failed_; }

 private:
  [[noreturn]] void Fail() {
    failed_ = true;
    throw AbortParse{};
  }
  bool failed_ = false;
};

// The parser settings every plan parse and the schema load use.
void Configure(xc::SAX2XMLReader* reader, xc::SecurityManager& security,
               bool validate) {
  reader->setFeature(xc::XMLUni::fgSAX2CoreNameSpaces, true);
  reader->setFeature(xc::XMLUni::fgSAX2CoreNameSpacePrefixes, false);
  reader->setFeature(xc::XMLUni::fgSAX2CoreValidation, validate);
  reader->setFeature(xc::XMLUni::fgXercesDynamic, false);
  reader->setFeature(xc::XMLUni::fgXercesSchema, validate);
  reader->setFeature(xc::XMLUni::fgXercesSchemaFullChecking, false);
  reader->setFeature(xc::XMLUni::fgXercesIdentityConstraintChecking, true);
  // Never follow schemaLocation hints, DTDs or entities: nothing is fetched.
  reader->setFeature(xc::XMLUni::fgXercesLoadSchema, false);
  reader->setFeature(xc::XMLUni::fgXercesLoadExternalDTD, false);
  reader->setFeature(xc::XMLUni::fgXercesDisableDefaultEntityResolution, true);
  reader->setFeature(xc::XMLUni::fgXercesUseCachedGrammarInParse, true);
  reader->setFeature(xc::XMLUni::fgXercesCacheGrammarFromParse, false);
  reader->setFeature(xc::XMLUni::fgXercesHandleMultipleImports, false);
  // The schema's <xs:annotation>s are documentation, which validation never
  // reads. Kept, they would be stored in a table ordered by their
  // addresses, and the serialised grammar (SerializeGrammar) would differ
  // from run to run.
  reader->setFeature(xc::XMLUni::fgXercesIgnoreAnnotations, true);
  security.setEntityExpansionLimit(16);
  reader->setProperty(xc::XMLUni::fgXercesSecurityManager, &security);
}

// A reader for one plan parse. With a grammar pool, the reader validates
// against the pool's (already loaded) grammar. Without `content`, the
// handler hears no elements: SAX2 then does not build their attribute
// lists, which is a sixth of a validation's time.
std::unique_ptr<xc::SAX2XMLReader> MakeReader(
    xc::DefaultHandler& handler, xc::SecurityManager& security, bool validate,
    xc::XMLGrammarPool* pool = nullptr, bool content = true) {
  std::unique_ptr<xc::SAX2XMLReader> reader(
      pool == nullptr ? xc::XMLReaderFactory::createXMLReader()
                      : xc::XMLReaderFactory::createXMLReader(
                            xc::XMLPlatformUtils::fgMemoryManager, pool));
  Configure(reader.get(), security, validate);
  if (content) reader->setContentHandler(&handler);
  reader->setErrorHandler(&handler);
  reader->setLexicalHandler(&handler);
  reader->setEntityResolver(&handler);
  reader->setDTDHandler(&handler);
  reader->setDeclarationHandler(&handler);
  return reader;
}

// Loads the XSD into the reader's grammar cache. Returns false (and
// reports) if the schema itself does not load: a build defect.
bool LoadSchema(xc::SAX2XMLReader& reader, std::string_view xsd,
                XercesHandler& handler) {
  xc::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xsd.data()),
                               xsd.size(), "biimaps.xsd", false);
  size_t before = handler.errors();
  xc::Grammar* grammar = nullptr;
  try {
    grammar = reader.loadGrammar(source, xc::Grammar::SchemaGrammarType, true);
  } catch (const AbortParse&) {
  }
  if (grammar == nullptr || handler.errors() != before) {
    handler.Report(MakeDiagnostic<Code::kSchemaViolation>(
        handler.file(), SourceLoc{},
        "the embedded plan schema failed to load"));
    return false;
  }
  return true;
}

// Counts the errors of a schema load.
class SchemaLoadErrors : public xc::DefaultHandler {
 public:
  void error(const xc::SAXParseException&) override { ++count; }
  void fatalError(const xc::SAXParseException&) override { ++count; }
  xc::InputSource* resolveEntity(const XMLCh* const,
                                 const XMLCh* const) override {
    ++count;  // the embedded schema imports nothing
    return nullptr;
  }
  size_t count = 0;
};

// Loads `xsd` into `pool` as the grammar every parse validates against
// (Configure's settings; the embedded schema imports nothing). False when
// the schema does not load cleanly.
bool LoadSchemaInto(xc::XMLGrammarPoolImpl& pool, std::string_view xsd) {
  try {
    SchemaLoadErrors errors;
    xc::SecurityManager security;
    std::unique_ptr<xc::SAX2XMLReader> reader(
        xc::XMLReaderFactory::createXMLReader(
            xc::XMLPlatformUtils::fgMemoryManager, &pool));
    Configure(reader.get(), security, true);
    reader->setErrorHandler(&errors);
    reader->setEntityResolver(&errors);
    xc::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xsd.data()),
                                 xsd.size(), "biimaps.xsd", false);
    source.setCopyBufToStream(false);
    xc::Grammar* grammar =
        reader->loadGrammar(source, xc::Grammar::SchemaGrammarType, true);
    return grammar != nullptr && errors.count == 0;
  } catch (...) {  // an XMLException, SAXException or OutOfMemoryException
    return false;
  }
}

// Loads `xsd` into a new grammar pool and locks the pool. nullptr when
// the schema does not load cleanly.
std::unique_ptr<xc::XMLGrammarPool> LoadGrammarPool(std::string_view xsd) {
  auto pool = std::make_unique<xc::XMLGrammarPoolImpl>(
      xc::XMLPlatformUtils::fgMemoryManager);
  if (!LoadSchemaInto(*pool, xsd)) return nullptr;
  pool->lockPool();
  return pool;
}

// SerializeGrammar's blob (compiler/xerces_reader.h): its magic, the
// header's four words, and where the payload starts.
constexpr std::string_view kGrammarMagic = "biimapsG";
constexpr size_t kGrammarHeaderBytes =
    kGrammarMagic.size() + 4 * sizeof(uint64_t);

ByteDigest DigestOf(const void* data, size_t n) {
  ByteHasher hasher;
  hasher.Update(data, n);
  return hasher.Digest();
}

void AppendWord(std::vector<unsigned char>& out, uint64_t word) {
  unsigned char bytes[8];
  std::memcpy(bytes, &word, sizeof bytes);
  out.insert(out.end(), bytes, bytes + sizeof bytes);
}

uint64_t WordAt(std::span<const unsigned char> blob, size_t at) {
  uint64_t word = 0;
  std::memcpy(&word, blob.data() + at, sizeof word);
  return word;
}

// The payload of `blob` if the blob was made from this `xsd` text and
// its payload is what was written: xerces is never given bytes that
// SerializeGrammar did not write for this schema text.
std::optional<std::span<const unsigned char>> GrammarPayload(
    std::string_view xsd, std::span<const unsigned char> blob) {
  if (blob.size() < kGrammarHeaderBytes ||
      std::memcmp(blob.data(), kGrammarMagic.data(), kGrammarMagic.size()) !=
          0) {
    return std::nullopt;
  }
  constexpr size_t kWords = kGrammarMagic.size();
  const ByteDigest made_from{WordAt(blob, kWords), WordAt(blob, kWords + 8)};
  const ByteDigest written{WordAt(blob, kWords + 16),
                           WordAt(blob, kWords + 24)};
  std::span<const unsigned char> payload = blob.subspan(kGrammarHeaderBytes);
  if (made_from != DigestOf(xsd.data(), xsd.size()) ||
      written != DigestOf(payload.data(), payload.size())) {
    return std::nullopt;
  }
  return payload;
}

// xerces' output stream into a vector.
class VectorOutput : public xc::BinOutputStream {
 public:
  explicit VectorOutput(std::vector<unsigned char>& out) : out_(out) {}
  [[nodiscard]] XMLFilePos curPos() const override { return out_.size(); }
  void writeBytes(const XMLByte* const bytes, const XMLSize_t n) override {
    out_.insert(out_.end(), bytes, bytes + n);
  }

 private:
  std::vector<unsigned char>& out_;
};

// The locked pool that `blob` holds for `xsd`; nullptr when it holds none
// (GrammarPayload), or this xerces does not read it: another
// serialisation level (a shared library other than the one the blob was
// made with) or anything else it throws for.
std::unique_ptr<xc::XMLGrammarPool> DeserializeGrammarPool(
    std::string_view xsd, std::span<const unsigned char> blob) {
  std::optional<std::span<const unsigned char>> payload =
      GrammarPayload(xsd, blob);
  if (!payload) return nullptr;
  auto pool = std::make_unique<xc::XMLGrammarPoolImpl>(
      xc::XMLPlatformUtils::fgMemoryManager);
  try {
    xc::BinMemInputStream in(payload->data(), payload->size(),
                             xc::BinMemInputStream::BufOpt_Reference);
    pool->deserializeGrammars(&in);
    if (!pool->getGrammarEnumerator().hasMoreElements()) return nullptr;
    pool->lockPool();
  } catch (...) {  // an XMLException or OutOfMemoryException
    return nullptr;
  }
  // A pool stored locked comes back locked but without the synchronised
  // string pool that lockPool makes, which parses on threads share.
  if (pool->getURIStringPool() == nullptr) return nullptr;
  return pool;
}

// The XSD's grammar, loaded once per schema text and shared by every parse
// after it: loading it costs more than parsing a small plan does, and
// reading its serialised form (`grammar`, when it is this text's) costs
// much less than parsing the text. A locked pool is read-only, and xerces
// lets parsers on any number of threads use one (the sweep and the tests
// parse in threads). nullptr when the schema does not load: the parse
// then loads it itself, which reports why. `origin`, if set, says how the
// entry was made.
xc::XMLGrammarPool* CachedGrammar(std::string_view xsd,
                                  std::span<const unsigned char> grammar,
                                  GrammarOrigin* origin = nullptr) {
  struct Entry {
    std::string xsd;
    std::unique_ptr<xc::XMLGrammarPool> pool;  // nullptr: does not load
    GrammarOrigin origin;
  };
  // A handful of schema texts at most (the embedded one, tests' variants);
  // beyond that, parses load their schema themselves.
  constexpr size_t kMaxEntries = 8;
  static std::mutex mutex;
  // Never destroyed: a parse on another thread may outlive static
  // destruction at exit.
  static auto* entries = new std::vector<Entry>();
  std::lock_guard<std::mutex> lock(mutex);
  for (const Entry& e : *entries) {
    if (e.xsd == xsd) {
      if (origin != nullptr) *origin = e.origin;
      return e.pool.get();
    }
  }
  if (entries->size() >= kMaxEntries) {
    if (origin != nullptr) *origin = GrammarOrigin::kUnloaded;
    return nullptr;
  }
  Entry entry{std::string(xsd), DeserializeGrammarPool(xsd, grammar),
              GrammarOrigin::kDeserialized};
  if (entry.pool == nullptr) {
    entry.pool = LoadGrammarPool(xsd);
    entry.origin = entry.pool == nullptr ? GrammarOrigin::kUnloaded
                                         : GrammarOrigin::kParsed;
  }
  entries->push_back(std::move(entry));
  if (origin != nullptr) *origin = entries->back().origin;
  return entries->back().pool.get();
}

}  // namespace

void EnsureXercesInitialized() {
  static std::once_flag once;
  std::call_once(once, [] { xc::XMLPlatformUtils::Initialize(); });
}

std::optional<std::vector<unsigned char>> SerializeGrammar(
    std::string_view xsd) {
  EnsureXercesInitialized();
  std::vector<unsigned char> payload;
  {
    xc::XMLGrammarPoolImpl pool(xc::XMLPlatformUtils::fgMemoryManager);
    if (!LoadSchemaInto(pool, xsd)) return std::nullopt;
    // Stored unlocked: a pool read back locked would lack the string pool
    // that lockPool makes (DeserializeGrammarPool).
    try {
      VectorOutput out(payload);
      pool.serializeGrammars(&out);
    } catch (...) {  // an XMLException or OutOfMemoryException
      return std::nullopt;
    }
  }
  std::vector<unsigned char> blob(kGrammarMagic.begin(), kGrammarMagic.end());
  blob.reserve(kGrammarHeaderBytes + payload.size());
  const ByteDigest made_from = DigestOf(xsd.data(), xsd.size());
  const ByteDigest written = DigestOf(payload.data(), payload.size());
  for (uint64_t word :
       {made_from.length, made_from.hash, written.length, written.hash}) {
    AppendWord(blob, word);
  }
  blob.insert(blob.end(), payload.begin(), payload.end());
  return blob;
}

GrammarOrigin CachedGrammarOrigin(std::string_view xsd,
                                  std::span<const unsigned char> grammar) {
  EnsureXercesInitialized();
  GrammarOrigin origin = GrammarOrigin::kUnloaded;
  (void)CachedGrammar(xsd, grammar, &origin);
  return origin;
}

XercesReader::XercesReader(std::string file, PositionMap& positions,
                           XmlContentHandler& content, DiagnosticSink& sink,
                           bool validating, const std::atomic<bool>* cancel)
    : handler_(std::make_unique<XercesHandler>(
          std::move(file), positions, content, sink, validating, cancel)) {}

XercesReader::~XercesReader() = default;

void XercesReader::Report(Diagnostic d) { handler_->Report(std::move(d)); }

size_t XercesReader::errors() const { return handler_->errors(); }

bool XercesReader::Run(std::string_view xml, bool transcoded,
                       std::string_view xsd,
                       std::span<const unsigned char> grammar) {
  XercesHandler& handler = *handler_;
  const std::string& file = handler.file();
  const bool validate = !xsd.empty();
  xc::SecurityManager security;
  bool ok = true;
  try {
    xc::XMLGrammarPool* pool = validate ? CachedGrammar(xsd, grammar) : nullptr;
    auto reader = MakeReader(handler, security, validate, pool);
    handler.set_reader(reader.get());
    if (validate && pool == nullptr && !LoadSchema(*reader, xsd, handler)) {
      ok = false;
    } else {
      xc::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xml.data()),
                                   xml.size(), file.c_str(), false);
      // xerces reads the caller's buffer in place instead of copying it.
      source.setCopyBufToStream(false);
      if (transcoded) source.setEncoding(u"UTF-8");
      try {
        reader->parse(source);
      } catch (const AbortParse&) {
      }
    }
  } catch (const xc::OutOfMemoryException&) {
    handler.Report(MakeDiagnostic<Code::kLimitExceeded>(
        file, SourceLoc{}, "memory needed to parse", "what is available"));
  } catch (const xc::XMLException& e) {
    handler.Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
        file, SourceLoc{static_cast<uint32_t>(e.getSrcLine()), 0},
        XercesMessage(e.getMessage())));
  } catch (const xc::SAXException& e) {
    handler.Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
        file, SourceLoc{}, XercesMessage(e.getMessage())));
  }
  handler.FlushPending();
  return ok;
}

namespace {

// The file behind a FileStream: read 1 MiB at a time with pread into a
// buffer of its own, every byte read hashed while it is in the cache.
class FileFeed {
 public:
  FileFeed(int fd, uint64_t max_bytes)
      : fd_(fd), max_bytes_(max_bytes), buffer_(kPiece) {}

  // Reads the first piece, before anything is given: whether ScreenHead
  // lets xerces read a file that starts so. A prolog that does not end
  // within the piece is refused rather than read on: the screen then
  // never holds more than the feed holds anyway.
  [[nodiscard]] bool ScreenFirstPiece() {
    const bool filled = Fill();
    if (failed_) return false;
    const std::string_view head(reinterpret_cast<const char*>(buffer_.data()),
                                filled ? end_ : 0);
    return ScreenHead(head, /*whole=*/at_end_) == HeadScreen::kReads;
  }
  // Up to `max` bytes of the file, after those given before; 0 at its end
  // (or on a failure, or past max_bytes: failed() then says so).
  size_t Read(unsigned char* to, size_t max) {
    if (next_ == end_ && !Fill()) return 0;
    const size_t n = std::min(max, end_ - next_);
    std::memcpy(to, buffer_.data() + next_, n);
    next_ += n;
    return n;
  }
  // Reads and hashes what is left of the file, unparsed.
  void Drain() {
    while (Fill()) {
    }
  }
  [[nodiscard]] uint64_t position() const { return offset_ - (end_ - next_); }
  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] ByteDigest digest() const { return hasher_.Digest(); }

 private:
  static constexpr size_t kPiece = kScreenedHeadBytes;

  // The next piece into the buffer, as full as the file allows (pread may
  // return less than asked); false at the end of the file.
  bool Fill() {
    if (failed_ || at_end_) return false;
    size_t n = 0;
    while (n < buffer_.size()) {
      const ssize_t got = ::pread(fd_, buffer_.data() + n, buffer_.size() - n,
                                  static_cast<off_t>(offset_ + n));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) {
        failed_ = true;
        return false;
      }
      if (got == 0) {
        at_end_ = true;
        break;
      }
      n += static_cast<size_t>(got);
    }
    if (n == 0) return false;
    hasher_.Update(buffer_.data(), n);
    offset_ += n;
    if (offset_ > max_bytes_) {
      failed_ = true;
      return false;
    }
    next_ = 0;
    end_ = n;
    return true;
  }

  int fd_;
  uint64_t max_bytes_;
  std::vector<unsigned char> buffer_;
  size_t next_ = 0;  // buffer_[next_, end_) not yet given
  size_t end_ = 0;
  uint64_t offset_ = 0;  // of the file, read so far
  bool at_end_ = false;  // a read found the end of the file
  bool failed_ = false;
  ByteHasher hasher_;
};

// xerces' input stream over a FileFeed, which outlives it.
class FileStream : public xc::BinInputStream {
 public:
  explicit FileStream(FileFeed& feed) : feed_(feed) {}
  [[nodiscard]] XMLFilePos curPos() const override { return feed_.position(); }
  XMLSize_t readBytes(XMLByte* to, XMLSize_t max) override {
    return feed_.Read(to, max);
  }
  [[nodiscard]] const XMLCh* getContentType() const override { return nullptr; }

 private:
  FileFeed& feed_;
};

// The source "plan" that xerces reads through a FileStream.
class FileSource : public xc::InputSource {
 public:
  explicit FileSource(FileFeed& feed) : InputSource("plan"), feed_(feed) {}
  [[nodiscard]] xc::BinInputStream* makeStream() const override {
    return new FileStream(feed_);
  }

 private:
  FileFeed& feed_;
};

// The validating parse of ValidateOnly and ValidateFile, from `source`.
// xerces is initialized (the source needs it too).
SchemaVerdict Validate(xc::InputSource& source, std::string_view xsd,
                       std::span<const unsigned char> grammar,
                       const std::atomic<bool>* cancel) {
  ValidityHandler handler;
  xc::SecurityManager security;
  try {
    xc::XMLGrammarPool* pool = CachedGrammar(xsd, grammar);
    if (pool == nullptr) return SchemaVerdict::kInvalid;
    auto reader = MakeReader(handler, security, /*validate=*/true, pool,
                             /*content=*/false);
    xc::XMLPScanToken token;
    bool more = reader->parseFirst(source, token);
    if (SawDoctype(*reader)) return SchemaVerdict::kInvalid;
    while (more) {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
        reader->parseReset(token);
        return SchemaVerdict::kCancelled;
      }
      more = reader->parseNext(token);
    }
  } catch (const AbortParse&) {
    return SchemaVerdict::kInvalid;
  } catch (...) {  // an XMLException, SAXException or OutOfMemoryException
    return SchemaVerdict::kInvalid;
  }
  return handler.failed() ? SchemaVerdict::kInvalid : SchemaVerdict::kValid;
}

}  // namespace

bool ValidatorReads(std::string_view xml, uint64_t max_file_bytes) {
  return xml.size() <= max_file_bytes && !HasUtf16Bom(xml) &&
         xml.find_first_not_of(" \t\r\n") != std::string_view::npos &&
         !FindDoctype(xml);
}

SchemaVerdict ValidateOnly(std::string_view xml, std::string_view xsd,
                           uint64_t max_file_bytes,
                           const std::atomic<bool>* cancel,
                           std::span<const unsigned char> grammar) {
  // What the reference parse would report before xerces, or treats
  // specially (UTF-16), is left to it: refused, unparsed.
  if (xsd.empty()) return SchemaVerdict::kInvalid;
  if (!ValidatorReads(xml, max_file_bytes)) return SchemaVerdict::kRefused;
  // Before any xerces object: a source transcodes its name.
  EnsureXercesInitialized();
  xc::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xml.data()),
                               xml.size(), "plan", false);
  source.setCopyBufToStream(false);
  return Validate(source, xsd, grammar, cancel);
}

SchemaVerdict ValidateFile(const std::string& path, std::string_view xsd,
                           uint64_t max_file_bytes,
                           const std::atomic<bool>* cancel, ByteDigest& fed,
                           std::span<const unsigned char> grammar) {
  fed = ByteDigest{};
  if (xsd.empty()) return SchemaVerdict::kInvalid;
  EnsureXercesInitialized();  // before FileSource, which transcodes its name
  // Not blocking: what is at `path` now may be a FIFO with no writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return SchemaVerdict::kInvalid;
  struct stat st {};
  SchemaVerdict verdict = SchemaVerdict::kInvalid;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    FileFeed feed(fd, max_file_bytes);
    if (!feed.ScreenFirstPiece()) {
      // Refused before xerces exists: no screen of the caller's own copy
      // vouches for these bytes (the caller may not have read yet), and
      // xerces would read a DOCTYPE's internal subset before any cancel
      // reached it.
      verdict =
          feed.failed() ? SchemaVerdict::kInvalid : SchemaVerdict::kRefused;
    } else {
      FileSource source(feed);
      verdict = Validate(source, xsd, grammar, cancel);
      // The verdict holds for the whole file only if xerces' bytes were
      // all of it: what it left unread is hashed too.
      if (verdict == SchemaVerdict::kValid) feed.Drain();
      if (feed.failed() && verdict == SchemaVerdict::kValid) {
        verdict = SchemaVerdict::kInvalid;
      }
    }
    fed = feed.digest();
  }
  ::close(fd);
  return verdict;
}

}  // namespace biimaps
