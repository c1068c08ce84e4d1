#include "compiler/xml_frontend.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>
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
#include <xercesc/util/OutOfMemoryException.hpp>
#include <xercesc/util/PlatformUtils.hpp>
#include <xercesc/util/SecurityManager.hpp>
#include <xercesc/util/XMLUni.hpp>
#include <xercesc/validators/DTD/DTDGrammar.hpp>
#include <xercesc/validators/common/Grammar.hpp>

#include "compiler/memory_hint.h"
#include "compiler/plan_builder.h"
#include "compiler/schema_hints.h"
#include "compiler/xml_document.h"
#include "compiler/xml_scan.h"

namespace biimaps {
namespace {

namespace xc = XERCES_CPP_NAMESPACE;

// Thrown from SAX callbacks to end the parse; caught in ParsePlan.
struct AbortParse {};

// Longest xerces message we pass on: a 20 MB attribute value must not
// become a 20 MB diagnostic.
constexpr size_t kMaxMessageBytes = 300;

void EnsureXercesInitialized() {
  static std::once_flag once;
  std::call_once(once, [] { xc::XMLPlatformUtils::Initialize(); });
}

// Appends the UTF-8 form of a UTF-16 string to `out`.
void AppendUtf8(const XMLCh* s, size_t n, std::string& out) {
  // Names and values are nearly always ASCII: copy that prefix at once.
  size_t ascii = 0;
  while (ascii < n && s[ascii] < 0x80) ++ascii;
  const size_t old_size = out.size();
  out.resize(old_size + ascii);
  for (size_t i = 0; i < ascii; ++i)
    out[old_size + i] = static_cast<char>(s[i]);
  for (size_t i = ascii; i < n; ++i) {
    uint32_t c = s[i];
    if (c >= 0xD800 && c < 0xDC00 && i + 1 < n && s[i + 1] >= 0xDC00 &&
        s[i + 1] < 0xE000) {
      c = 0x10000 + ((c - 0xD800) << 10) + (s[i + 1] - 0xDC00);
      ++i;
    }
    AppendCodePointUtf8(c, out);
  }
}

std::string Utf8(const XMLCh* s) {
  std::string out;
  if (s != nullptr) AppendUtf8(s, xc::XMLString::stringLen(s), out);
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

// Whether the document starts with a UTF-16 byte order mark.
bool HasUtf16Bom(std::string_view xml) {
  return xml.size() >= 2 && ((xml[0] == '\xFE' && xml[1] == '\xFF') ||
                             (xml[0] == '\xFF' && xml[1] == '\xFE'));
}

// A UTF-16 document (by its BOM) as UTF-8, so that one byte-based
// position map serves every document; nullopt for other documents, and
// for UTF-16 that does not decode (xerces then reports it).

std::optional<std::string> Utf16ToUtf8(std::string_view xml) {
  if (!HasUtf16Bom(xml) || xml.size() % 2 != 0) return std::nullopt;
  const bool big = xml[0] == '\xFE';
  std::u16string units((xml.size() - 2) / 2, u'\0');
  for (size_t i = 0; i < units.size(); ++i) {
    auto hi = static_cast<unsigned char>(xml[2 + 2 * i + (big ? 0 : 1)]);
    auto lo = static_cast<unsigned char>(xml[2 + 2 * i + (big ? 1 : 0)]);
    units[i] = static_cast<char16_t>(hi << 8 | lo);
  }
  for (size_t i = 0; i < units.size(); ++i) {
    bool high = units[i] >= 0xD800 && units[i] < 0xDC00;
    bool low = units[i] >= 0xDC00 && units[i] < 0xE000;
    if (low || (high && (i + 1 >= units.size() || units[i + 1] < 0xDC00 ||
                         units[i + 1] >= 0xE000))) {
      return std::nullopt;
    }
    if (high) ++i;
  }
  std::string out;
  out.reserve(units.size() * 3 / 2);
  AppendUtf8(units.data(), units.size(), out);
  return out;
}

// Where a document's characters sit, from its first four bytes (XML 1.0
// Appendix F): code units of `step` bytes (1, 2 or 4), the first one's
// low byte at `start`. UTF-32 and UTF-16 are found with or without a byte
// order mark; everything else is read a byte at a time.
struct UnitLayout {
  size_t start = 0;
  size_t step = 1;
};

UnitLayout DetectLayout(std::string_view xml) {
  auto b = [&](size_t i) {
    return i < xml.size() ? static_cast<unsigned char>(xml[i]) : 0x100U;
  };
  if (xml.size() >= 4) {
    if (b(0) == 0 && b(1) == 0 && b(2) == 0xFE && b(3) == 0xFF) return {7, 4};
    if (b(0) == 0xFF && b(1) == 0xFE && b(2) == 0 && b(3) == 0) return {4, 4};
    if (b(0) == 0 && b(1) == 0 && b(2) == 0 && b(3) != 0) return {3, 4};
    if (b(0) != 0 && b(1) == 0 && b(2) == 0 && b(3) == 0) return {0, 4};
    if (b(0) == 0 && b(1) == 0 && b(2) != 0 && b(3) == 0) return {2, 4};
    if (b(0) == 0 && b(1) != 0 && b(2) == 0 && b(3) == 0) return {1, 4};
  }
  if (b(0) == 0xFE && b(1) == 0xFF) return {3, 2};
  if (b(0) == 0xFF && b(1) == 0xFE) return {2, 2};
  if (xml.size() >= 2 && b(0) == 0) return {1, 2};
  if (xml.size() >= 2 && b(1) == 0) return {0, 2};
  return {};
}

// The document's characters as bytes, for the prolog scan: a code unit
// whose other bytes are not all zero (not ASCII) becomes 0x80.
std::string NarrowUnits(std::string_view xml, UnitLayout layout) {
  std::string out;
  out.reserve(xml.size() / layout.step + 1);
  const size_t low = layout.start % layout.step;
  for (size_t i = layout.start; i < xml.size(); i += layout.step) {
    const size_t unit = i - low;
    bool ascii = unit + layout.step <= xml.size();
    for (size_t k = 0; ascii && k < layout.step; ++k) {
      if (unit + k != i && xml[unit + k] != '\0') ascii = false;
    }
    out.push_back(ascii ? xml[i] : '\x80');
  }
  return out;
}

// xerces calls startDTD only for some DOCTYPEs (not for a bare
// `<!DOCTYPE plan>`), so the prolog is also scanned before parsing, in
// whatever encoding the first bytes say, to its end however long it is
// (comments and processing instructions may fill megabytes); Handler
// asks xerces as well (SawDoctype). Returns where a DOCTYPE starts, if
// there is one.
std::optional<SourceLoc> FindDoctype(std::string_view xml) {
  const UnitLayout layout = DetectLayout(xml);
  std::string narrow;
  if (layout.step > 1) narrow = NarrowUnits(xml, layout);
  std::string_view p = layout.step > 1 ? std::string_view(narrow) : xml;
  size_t at = p.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  while (at < p.size()) {
    at = p.find_first_not_of(" \t\r\n", at);
    if (at == std::string_view::npos) return std::nullopt;
    std::string_view rest = p.substr(at);
    size_t end = std::string_view::npos;
    if (rest.substr(0, 4) == "<!--") {
      end = rest.find("-->", 4);
      if (end != std::string_view::npos) end += 3;
    } else if (rest.substr(0, 2) == "<?") {
      end = rest.find("?>", 2);
      if (end != std::string_view::npos) end += 2;
    } else if (rest.substr(0, 9) == "<!DOCTYPE") {
      return LineMap(p).LocOf(at);
    }
    if (end == std::string_view::npos) return std::nullopt;
    at += end;
  }
  return std::nullopt;
}

// True when every byte of [p, p + n) is ASCII; eight bytes at a time.
bool IsAscii(const char* p, size_t n) {
  uint64_t acc = 0;
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    acc |= word;
  }
  for (; i < n; ++i) acc |= static_cast<unsigned char>(p[i]);
  return (acc & 0x8080808080808080ull) == 0;
}

// Maps xerces positions (line, UTF-16 column) to byte offsets and back.
// Lines are numbered as LineMap numbers them (LF, CRLF and lone CR end a
// line). A line of ASCII only, which is nearly every line of a plan, maps
// by arithmetic; other lines are walked, remembering where the last
// lookup ended on its line (lookups arrive in mostly increasing order), so
// the whole document costs linear time.
class PositionMap {
 public:
  explicit PositionMap(std::string_view text) : text_(text) {
    // Byte arithmetic only holds for UTF-8 (or ASCII) documents.
    utf8_ = !(text.size() >= 2 && ((text[0] == '\xFE' && text[1] == '\xFF') ||
                                   (text[0] == '\xFF' && text[1] == '\xFE') ||
                                   text[0] == '\0' || text[1] == '\0'));
    const char* data = text.data();
    const size_t size = text.size();
    const bool has_cr = size > 0 && std::memchr(data, '\r', size) != nullptr;
    starts_.reserve(size / 40 + 1);
    size_t pos = 0;
    while (true) {
      size_t eol = size;
      if (!has_cr) {
        const void* nl = std::memchr(data + pos, '\n', size - pos);
        if (nl != nullptr)
          eol = static_cast<size_t>(static_cast<const char*>(nl) - data);
      } else {
        for (eol = pos; eol < size && data[eol] != '\n' && data[eol] != '\r';)
          ++eol;
      }
      starts_.push_back(pos | (IsAscii(data + pos, eol - pos) ? 0 : kNonAscii));
      if (eol >= size) break;
      pos = eol + 1;
      if (data[eol] == '\r' && pos < size && data[pos] == '\n') ++pos;
    }
  }

  [[nodiscard]] bool usable() const { return utf8_; }
  [[nodiscard]] std::string_view text() const { return text_; }

  // Byte offset of loc, clamped to its line (and to the text).
  size_t OffsetOf(SourceLoc loc) {
    if (loc.line == 0) return 0;
    if (loc.line > starts_.size()) return text_.size();
    const size_t start = Start(loc.line);
    if (Ascii(loc.line)) {
      const size_t column = loc.column == 0 ? 1 : loc.column;
      return std::min(start + column - 1, ContentEnd(loc.line));
    }
    if (loc.line != line_ || loc.column < column_) {
      line_ = loc.line;
      offset_ = start;
      column_ = 1;
    }
    while (column_ < loc.column && offset_ < text_.size() &&
           text_[offset_] != '\n' && text_[offset_] != '\r') {
      Step();
    }
    return offset_;
  }

  SourceLoc LocOf(size_t offset) const {
    offset = std::min(offset, text_.size());
    // The last line starting at or before offset.
    size_t lo = 0;
    size_t hi = starts_.size();
    while (hi - lo > 1) {
      size_t mid = lo + (hi - lo) / 2;
      if ((starts_[mid] & ~kNonAscii) <= offset) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    const auto line = static_cast<uint32_t>(lo + 1);
    const size_t start = Start(line);
    if (Ascii(line))
      return SourceLoc{line, static_cast<uint32_t>(offset - start + 1)};
    uint32_t column = 1;
    for (size_t i = start; i < offset;) {
      const Utf8Step step = Utf8StepAt(text_, i);
      column += step.units;
      i += step.bytes;
    }
    return SourceLoc{line, column};
  }

  // Loc of `offset`, which is at or before `anchor` (at `anchor_offset`).
  SourceLoc LocAtOrBefore(size_t offset, SourceLoc anchor,
                          size_t anchor_offset) const {
    if (anchor.line == 0 || anchor.line > starts_.size() ||
        offset < Start(anchor.line)) {
      return LocOf(offset);  // on an earlier line
    }
    return LocBefore(offset, anchor, anchor_offset);
  }

  // Loc of `offset`, known to be on the same line as `anchor` at
  // `anchor_offset` and before it.
  SourceLoc LocBefore(size_t offset, SourceLoc anchor,
                      size_t anchor_offset) const {
    uint32_t units = 0;
    if (anchor.line != 0 && anchor.line <= starts_.size() &&
        Ascii(anchor.line)) {
      units = static_cast<uint32_t>(anchor_offset - offset);
    } else {
      for (size_t i = offset; i < anchor_offset;) {
        const Utf8Step step = Utf8StepAt(text_, i);
        units += step.units;
        i += step.bytes;
      }
    }
    return SourceLoc{anchor.line,
                     anchor.column > units ? anchor.column - units : 1};
  }

 private:
  static constexpr uint64_t kNonAscii = uint64_t{1} << 63;

  [[nodiscard]] size_t Start(uint32_t line) const {
    return static_cast<size_t>(starts_[line - 1] & ~kNonAscii);
  }
  [[nodiscard]] bool Ascii(uint32_t line) const {
    return (starts_[line - 1] & kNonAscii) == 0;
  }
  // Where line `line`'s text ends (its terminator, or the end of text).
  [[nodiscard]] size_t ContentEnd(uint32_t line) const {
    if (line >= starts_.size()) return text_.size();
    size_t next = Start(line + 1);
    size_t end = next - 1;  // the terminator's last byte
    if (text_[end] == '\n' && end > Start(line) && text_[end - 1] == '\r')
      --end;
    return end;
  }

  void Step() {
    const Utf8Step step = Utf8StepAt(text_, offset_);
    column_ += step.units;
    offset_ += step.bytes;
  }

  std::string_view text_;
  // Byte offset of each line's first byte; the top bit marks lines that
  // are not all ASCII.
  std::vector<uint64_t> starts_;
  bool utf8_ = true;
  uint32_t line_ = 0;
  uint32_t column_ = 1;
  size_t offset_ = 0;
};

// Finds the start of attribute `name` in the start-tag text `tag`
// ("<goal name='a' id='3'>"); npos when absent.
size_t FindAttribute(std::string_view tag, std::string_view name) {
  size_t i = 1;
  while (i < tag.size() && !std::strchr(" \t\r\n/>", tag[i]))
    ++i;  // element name
  while (i < tag.size()) {
    while (i < tag.size() && std::strchr(" \t\r\n", tag[i])) ++i;
    size_t begin = i;
    while (i < tag.size() && !std::strchr(" \t\r\n=/>", tag[i])) ++i;
    std::string_view attr = tag.substr(begin, i - begin);
    if (attr.empty()) return std::string_view::npos;
    while (i < tag.size() && std::strchr(" \t\r\n=", tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\''))
      return std::string_view::npos;
    size_t close = tag.find(tag[i], i + 1);
    if (close == std::string_view::npos) return std::string_view::npos;
    if (attr == name) return begin;
    i = close + 1;
  }
  return std::string_view::npos;
}

// The element being started: xerces reports the position just past the
// start tag; diagnostics point at its '<' and at attributes.
class TagSite : public ElementSite {
 public:
  TagSite(PositionMap& positions, SourceLoc end) : positions_(positions) {
    loc_ = end;
    end_ = end;
    if (!positions.usable()) return;
    std::string_view text = positions.text();
    end_offset_ = positions.OffsetOf(end);
    if (end_offset_ == 0 || end_offset_ > text.size() ||
        text[end_offset_ - 1] != '>')
      return;
    // '<' cannot occur inside a start tag's attribute values.
    size_t lt = text.rfind('<', end_offset_ - 1);
    if (lt == std::string_view::npos) return;
    tag_ = text.substr(lt, end_offset_ - lt);
    tag_offset_ = lt;
    loc_ = Locate(lt);
  }

  // The start tag at [tag_begin, tag_end) of the text, as ScanXml
  // reports it: the same sites as xerces' position just past its '>'.
  TagSite(PositionMap& positions, size_t tag_begin, size_t tag_end)
      : positions_(positions) {
    end_offset_ = tag_end;
    end_ = positions.LocOf(tag_end);
    tag_ = positions.text().substr(tag_begin, tag_end - tag_begin);
    tag_offset_ = tag_begin;
    loc_ = Locate(tag_begin);
  }

  [[nodiscard]] SourceLoc loc() const override { return loc_; }

  [[nodiscard]] SourceLoc AttributeLoc(std::string_view name) const override {
    size_t at = FindAttribute(tag_, name);
    if (at == std::string_view::npos) return loc_;
    return Locate(tag_offset_ + at);
  }

 private:
  [[nodiscard]] SourceLoc Locate(size_t offset) const {
    return positions_.LocAtOrBefore(offset, end_, end_offset_);
  }

  PositionMap& positions_;
  SourceLoc loc_;
  SourceLoc end_;
  size_t end_offset_ = 0;
  size_t tag_offset_ = 0;
  std::string_view tag_;
};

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

// SAX2 callbacks: content to the builder, errors to the sink, and every
// DTD or entity refused.
class Handler : public xc::DefaultHandler {
 public:
  // `validating`: schema errors can arrive, so where children began is
  // remembered for them (see NoteChild).
  // `cancel`, if set, ends the parse at the next element once it is true.
  Handler(std::string file, PositionMap& positions, XmlContentHandler& content,
          DiagnosticSink& sink, bool validating,
          const std::atomic<bool>* cancel)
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
    AppendUtf8(localname, xc::XMLString::stringLen(localname), name_);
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
  SourceLoc Here() const {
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
  std::optional<SourceLoc> OffendingChild(std::string_view message) const {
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
      AppendUtf8(local, xc::XMLString::stringLen(local), name);
      AppendUtf8(val, xc::XMLString::stringLen(val), value);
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

// Feeds the builder from ScanXml, ending the scan once *cancel is set.
class ScanFeeder : public XmlScanHandler {
 public:
  ScanFeeder(PositionMap& positions, PlanBuilder& builder,
             const std::atomic<bool>* cancel)
      : positions_(positions), builder_(builder), cancel_(cancel) {}

  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes, size_t tag_begin,
                    size_t tag_end) override {
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
      return false;
    }
    TagSite site(positions_, tag_begin, tag_end);
    return builder_.StartElement(name, attributes, site) !=
           PlanBuilder::Status::kStop;
  }
  void EndElement() override { builder_.EndElement(); }

 private:
  PositionMap& positions_;
  PlanBuilder& builder_;
  const std::atomic<bool>* cancel_;
};

bool HasCode(const DiagnosticList& list, Code code) {
  return std::any_of(list.items().begin(), list.items().end(),
                     [code](const Diagnostic& d) { return d.code == code; });
}

// Forwards what a sink held once it is known to stand.
void Replay(DiagnosticList& held, DiagnosticSink& sink) {
  for (Diagnostic& d : held.Take()) sink.Report(std::move(d));
}

// Counts errors that the builder reports directly (limits, format).
class CountingSink : public DiagnosticSink {
 public:
  explicit CountingSink(Handler*& handler) : handler_(handler) {}
  void Report(Diagnostic d) override { handler_->Report(std::move(d)); }

 private:
  Handler*& handler_;
};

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
                Handler& handler) {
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

// Loads `xsd` into a new grammar pool and locks the pool. nullptr when
// the schema does not load cleanly.
std::unique_ptr<xc::XMLGrammarPool> LoadGrammarPool(std::string_view xsd) {
  auto pool = std::make_unique<xc::XMLGrammarPoolImpl>(
      xc::XMLPlatformUtils::fgMemoryManager);
  try {
    SchemaLoadErrors errors;
    xc::SecurityManager security;
    std::unique_ptr<xc::SAX2XMLReader> reader(
        xc::XMLReaderFactory::createXMLReader(
            xc::XMLPlatformUtils::fgMemoryManager, pool.get()));
    Configure(reader.get(), security, true);
    reader->setErrorHandler(&errors);
    reader->setEntityResolver(&errors);
    xc::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xsd.data()),
                                 xsd.size(), "biimaps.xsd", false);
    source.setCopyBufToStream(false);
    xc::Grammar* grammar =
        reader->loadGrammar(source, xc::Grammar::SchemaGrammarType, true);
    if (grammar == nullptr || errors.count != 0) return nullptr;
  } catch (...) {  // an XMLException, SAXException or OutOfMemoryException
    return nullptr;
  }
  pool->lockPool();
  return pool;
}

// The XSD's grammar, loaded once per schema text and shared by every parse
// after it: loading it costs more than parsing a small plan does. A locked
// pool is read-only, and xerces lets parsers on any number of threads use
// one (the sweep and the tests parse in threads). nullptr when the schema
// does not load: the parse then loads it itself, which reports why.
xc::XMLGrammarPool* CachedGrammar(std::string_view xsd) {
  struct Entry {
    std::string xsd;
    std::unique_ptr<xc::XMLGrammarPool> pool;  // nullptr: does not load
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
    if (e.xsd == xsd) return e.pool.get();
  }
  if (entries->size() >= kMaxEntries) return nullptr;
  entries->push_back(Entry{std::string(xsd), LoadGrammarPool(xsd)});
  return entries->back().pool.get();
}

// Where a document that is UTF-8 by its declaration (or for want of one)
// first breaks UTF-8, with the bytes; xerces reports these at the end of
// the buffer it was decoding, often lines away. Overlong forms,
// surrogates, code points beyond U+10FFFF, stray continuation bytes and
// sequences cut short are all invalid (RFC 3629).
struct BadUtf8 {
  size_t offset = 0;
  std::string bytes;  // "0xC3 0x28"
};

bool DeclaresUtf8(std::string_view xml) {
  if (xml.substr(0, 3) == "\xEF\xBB\xBF") xml.remove_prefix(3);
  if (xml.substr(0, 5) != "<?xml") return true;
  std::string_view decl = xml.substr(0, xml.find("?>"));
  size_t at = decl.find("encoding");
  if (at == std::string_view::npos) return true;
  size_t quote = decl.find_first_of("\"'", at);
  if (quote == std::string_view::npos) return true;
  size_t end = decl.find(decl[quote], quote + 1);
  std::string name(decl.substr(quote + 1, end == std::string_view::npos
                                              ? std::string_view::npos
                                              : end - quote - 1));
  for (char& c : name)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name == "UTF-8" || name == "UTF8";
}

std::optional<BadUtf8> FindBadUtf8(std::string_view xml) {
  const auto* p = reinterpret_cast<const unsigned char*>(xml.data());
  const size_t size = xml.size();
  for (size_t i = 0; i < size;) {
    const unsigned char b = p[i];
    if (b < 0x80) {
      ++i;
      continue;
    }
    size_t n = 0;
    unsigned char lo = 0x80;
    unsigned char hi = 0xBF;
    if (b >= 0xC2 && b <= 0xDF) {
      n = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      n = 3;
      if (b == 0xE0) lo = 0xA0;  // overlong
      if (b == 0xED) hi = 0x9F;  // surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      n = 4;
      if (b == 0xF0) lo = 0x90;  // overlong
      if (b == 0xF4) hi = 0x8F;  // beyond U+10FFFF
    }
    size_t good = n == 0 ? 0 : 1;
    while (good > 0 && good < n && i + good < size) {
      const unsigned char c = p[i + good];
      if (c < (good == 1 ? lo : 0x80) || c > (good == 1 ? hi : 0xBF)) break;
      ++good;
    }
    if (n != 0 && good == n) {
      i += n;
      continue;
    }
    BadUtf8 bad;
    bad.offset = i;
    for (size_t k = i; k < std::min(size, i + std::max<size_t>(good + 1, 1));
         ++k) {
      if (!bad.bytes.empty()) bad.bytes += ' ';
      bad.bytes += fmt::format("0x{:02X}", p[k]);
    }
    return bad;
  }
  return std::nullopt;
}

}  // namespace

namespace {

// A plan's elements, to the plan builder.
class PlanContent : public XmlContentHandler {
 public:
  explicit PlanContent(PlanBuilder& builder) : builder_(builder) {}
  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes,
                    const ElementSite& site) override {
    return builder_.StartElement(name, attributes, site) !=
           PlanBuilder::Status::kStop;
  }
  void EndElement() override { builder_.EndElement(); }
  [[nodiscard]] bool DropsEarlierErrors() const override {
    return builder_.unsupported_format();
  }

 private:
  PlanBuilder& builder_;
};

// What is refused before any parse: too large, empty, a DOCTYPE. False
// when it reported one of them.
bool PrecheckDocument(std::string_view xml, const std::string& file,
                      const FrontEndLimits& limits, std::string_view what,
                      DiagnosticSink& sink) {
  if (xml.size() > limits.max_file_bytes) {
    sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
        file, SourceLoc{}, fmt::format("file size {} bytes", xml.size()),
        fmt::format("{} bytes", limits.max_file_bytes)));
    return false;
  }
  if (xml.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    sink.Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
        file, SourceLoc{1, 1}, fmt::format("the document is empty: {}", what)));
    return false;
  }
  if (auto doctype = FindDoctype(xml)) {
    sink.Report(MakeDiagnostic<Code::kForbiddenConstruct>(
        file, *doctype, "a DOCTYPE declaration"));
    return false;
  }
  return true;
}

// xerces reports broken UTF-8 where its decode buffer ends, often lines
// away; this finds it first and reports it where it is. False when it
// reported. `transcoded`: the document was UTF-16, now UTF-8.
bool CheckUtf8(std::string_view xml, bool transcoded,
               const PositionMap& positions, const std::string& file,
               DiagnosticSink& sink) {
  if (transcoded || !DeclaresUtf8(xml)) return true;
  std::optional<BadUtf8> bad = FindBadUtf8(xml);
  if (!bad) return true;
  sink.Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
      file, positions.LocOf(bad->offset),
      fmt::format("invalid UTF-8: {} does not encode a character",
                  bad->bytes)));
  return false;
}

// The xerces pass over a prechecked document, validating against `xsd`
// unless it is empty; what it finds goes to the handler. False when the
// schema itself did not load (reported).
bool RunXerces(std::string_view xml, const std::string& file, bool transcoded,
               std::string_view xsd, Handler& handler) {
  const bool validate = !xsd.empty();
  xc::SecurityManager security;
  bool ok = true;
  try {
    xc::XMLGrammarPool* pool = validate ? CachedGrammar(xsd) : nullptr;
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

// ParseCancellable below, reporting everything it finds.
std::optional<Plan> ParseUncapped(std::string_view xml, std::string file,
                                  const FrontEndOptions& options,
                                  DiagnosticSink& sink,
                                  const std::atomic<bool>* cancel,
                                  bool accepted) {
  if (!PrecheckDocument(xml, file, options.limits,
                        "a plan starts with a <plan> element", sink)) {
    return std::nullopt;
  }
  EnsureXercesInitialized();
  // UTF-16 is parsed as its UTF-8 equivalent, the encoding forced so the
  // declaration's "UTF-16" is not believed.
  std::optional<std::string> utf8 = Utf16ToUtf8(xml);
  if (utf8) xml = *utf8;
  PositionMap positions(xml);
  if (!CheckUtf8(xml, utf8.has_value(), positions, file, sink)) {
    return std::nullopt;
  }
  const bool validate = !options.schema_xsd.empty();
  if (accepted && !validate && !utf8 && positions.usable()) {
    // Held until the scan is known to have read the whole document: what
    // it does not read, xerces reads from the start.
    DiagnosticList held;
    PlanBuilder builder(file, options.limits, held);
    builder.ReserveFor(xml.size());
    ScanFeeder feeder(positions, builder, cancel);
    if (ScanXml(xml, feeder) != ScanStatus::kNotRead) {
      std::optional<Plan> plan = builder.Finish(!held.HasErrors());
      Replay(held, sink);
      return plan;
    }
  }
  Handler* handler_ptr = nullptr;
  CountingSink builder_sink(handler_ptr);
  PlanBuilder builder(file, options.limits, builder_sink);
  builder.ReserveFor(xml.size());
  PlanContent content(builder);
  // The schema's names as "did you mean" help on BIM002 (schema_hints.h).
  SchemaHintSink hinted(options.schema_xsd, sink);
  Handler handler(file, positions, content, hinted, validate, cancel);
  handler_ptr = &handler;
  if (!RunXerces(xml, file, utf8.has_value(), options.schema_xsd, handler)) {
    return std::nullopt;
  }
  return builder.Finish(handler.errors() == 0);
}

// ParsePlan, ended early (with a meaningless result) once *cancel is set.
// `accepted`: the caller has (or will have, and will otherwise discard the
// result) the schema's word that the document is valid, so a document
// without the schema may be read with ScanXml. At most
// limits.max_diagnostics are reported, the last with a note of the rest.
std::optional<Plan> ParseCancellable(std::string_view xml, std::string file,
                                     const FrontEndOptions& options,
                                     DiagnosticSink& sink,
                                     const std::atomic<bool>* cancel,
                                     bool accepted) {
  CappedSink capped(sink, std::max<size_t>(options.limits.max_diagnostics, 1));
  std::optional<Plan> plan =
      ParseUncapped(xml, std::move(file), options, capped, cancel, accepted);
  capped.Finish();
  return plan;
}

}  // namespace

std::optional<Plan> ParsePlan(std::string_view xml, std::string file,
                              const FrontEndOptions& options,
                              DiagnosticSink& sink) {
  return ParseCancellable(xml, std::move(file), options, sink, nullptr,
                          /*accepted=*/false);
}

std::optional<Plan> BuildAccepted(std::string_view xml, std::string file,
                                  const FrontEndOptions& options,
                                  DiagnosticSink& sink) {
  FrontEndOptions build_options = options;
  build_options.schema_xsd = {};
  return ParseCancellable(xml, std::move(file), build_options, sink, nullptr,
                          /*accepted=*/true);
}

bool ParseValidatedXml(std::string_view xml, const std::string& file,
                       std::string_view xsd, const FrontEndLimits& limits,
                       std::string_view what, XmlContentHandler& content,
                       DiagnosticSink& sink) {
  if (xsd.empty() || !PrecheckDocument(xml, file, limits, what, sink)) {
    return false;
  }
  EnsureXercesInitialized();
  std::optional<std::string> utf8 = Utf16ToUtf8(xml);
  if (utf8) xml = *utf8;
  PositionMap positions(xml);
  if (!CheckUtf8(xml, utf8.has_value(), positions, file, sink)) return false;
  Handler handler(file, positions, content, sink, /*validating=*/true,
                  /*cancel=*/nullptr);
  return RunXerces(xml, file, utf8.has_value(), xsd, handler) &&
         handler.errors() == 0;
}

namespace {

enum class Verdict : uint8_t { kValid, kInvalid, kCancelled };

// SchemaAccepts, read token by token (xerces' progressive parse) so that
// *cancel, once set, ends it within one token: the caller no longer needs
// the answer (LoadPlanFileThen's build stopped at a limit, or failed).
Verdict Validate(std::string_view xml, const FrontEndOptions& options,
                 const std::atomic<bool>* cancel) {
  // What the reference parse would report before xerces, or treats
  // specially (UTF-16), is left to it: "no".
  if (options.schema_xsd.empty() ||
      xml.size() > options.limits.max_file_bytes ||
      xml.find_first_not_of(" \t\r\n") == std::string_view::npos ||
      FindDoctype(xml) || HasUtf16Bom(xml)) {
    return Verdict::kInvalid;
  }
  EnsureXercesInitialized();
  ValidityHandler handler;
  xc::SecurityManager security;
  try {
    xc::XMLGrammarPool* pool = CachedGrammar(options.schema_xsd);
    if (pool == nullptr) return Verdict::kInvalid;
    auto reader = MakeReader(handler, security, /*validate=*/true, pool,
                             /*content=*/false);
    xc::MemBufInputSource source(reinterpret_cast<const XMLByte*>(xml.data()),
                                 xml.size(), "plan", false);
    source.setCopyBufToStream(false);
    xc::XMLPScanToken token;
    bool more = reader->parseFirst(source, token);
    if (SawDoctype(*reader)) return Verdict::kInvalid;
    while (more) {
      if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) {
        reader->parseReset(token);
        return Verdict::kCancelled;
      }
      more = reader->parseNext(token);
    }
  } catch (const AbortParse&) {
    return Verdict::kInvalid;
  } catch (...) {  // an XMLException, SAXException or OutOfMemoryException
    return Verdict::kInvalid;
  }
  return handler.failed() ? Verdict::kInvalid : Verdict::kValid;
}

}  // namespace

bool SchemaAccepts(std::string_view xml, const FrontEndOptions& options) {
  return Validate(xml, options, nullptr) == Verdict::kValid;
}

std::optional<IoError> ReadFileBytes(const std::string& path,
                                     uint64_t max_bytes, std::string& out,
                                     bool& too_large) {
  too_large = false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return IoError{
        fmt::format("cannot open '{}': {}", path, std::strerror(errno))};
  }
  struct stat st {};
  uint64_t expected = 0;
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      return IoError{fmt::format("cannot read '{}': Is a directory", path)};
    }
    // Refuse before reading a byte: a huge file costs nothing.
    if (S_ISREG(st.st_mode) && static_cast<uint64_t>(st.st_size) > max_bytes) {
      too_large = true;
      out.clear();
      return std::nullopt;
    }
    if (S_ISREG(st.st_mode)) expected = static_cast<uint64_t>(st.st_size);
  }
  out.clear();
  // A regular file in one read, into a buffer of its size: no copies as
  // the buffer grows (plans may be hundreds of megabytes).
  if (expected > 0) {
    out.reserve(expected);
    AdviseHugePages(out.data(), expected);
    out.resize(expected);
    in.read(out.data(), static_cast<std::streamsize>(expected));
    out.resize(static_cast<size_t>(in.gcount()));
    if (in.bad())
      return IoError{
          fmt::format("cannot read '{}': {}", path, std::strerror(errno))};
    if (out.size() < expected)
      return std::nullopt;  // it shrank: what was there
  }
  // Pipes and other unsized files, or a file that grew since stat: read
  // in chunks up to the limit.
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    out.append(chunk, static_cast<size_t>(in.gcount()));
    if (out.size() > max_bytes) {
      too_large = true;
      out.clear();
      return std::nullopt;
    }
  }
  if (in.bad())
    return IoError{
        fmt::format("cannot read '{}': {}", path, std::strerror(errno))};
  return std::nullopt;
}

namespace {

// Reads `path` for LoadPlanFile and LoadPlanFileThen: the bytes, or the
// result to return (an IoError, or nothing after a size BIM004).
std::optional<LoadResult> ReadPlanBytes(const std::string& path,
                                        const FrontEndOptions& options,
                                        DiagnosticSink& sink,
                                        std::string& bytes) {
  LoadResult result;
  bool too_large = false;
  result.io_error =
      ReadFileBytes(path, options.limits.max_file_bytes, bytes, too_large);
  if (result.io_error) return result;
  if (too_large) {
    sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
        path, SourceLoc{}, "file size",
        fmt::format("{} bytes", options.limits.max_file_bytes)));
    return result;
  }
  return std::nullopt;
}

}  // namespace

LoadResult LoadPlanFileThen(
    const std::string& path, const FrontEndOptions& options,
    DiagnosticSink& sink,
    const std::function<void(const Plan&, DiagnosticSink&)>& then) {
  std::string bytes;
  if (auto early = ReadPlanBytes(path, options, sink, bytes))
    return std::move(*early);
  // The reference: one validating parse, then `then` on a clean plan.
  auto reference = [&] {
    LoadResult result;
    ErrorCounter counter(sink);
    result.plan = ParsePlan(bytes, path, options, counter);
    if (result.plan && counter.errors() == 0) {
      then(*result.plan, sink);
      result.then_ran = true;
    }
    return result;
  };
  if (options.schema_xsd.empty() || bytes.size() < options.overlap_min_bytes) {
    return reference();
  }
  // Validate on a second thread while this one builds the plan without
  // the schema and runs `then` on it. When the document is valid, that
  // build reports what the validating parse reports and builds its plan:
  // the builder applies the schema's defaults and reads values as the
  // schema normalizes them (tests/compiler/overlapped_load_test.cc and the
  // front-end fuzzer hold the two to it), and the schema has nothing to
  // add. When it is not, the work is thrown away (the build stops as soon
  // as the validator knows) and the reference runs from the start.
  std::atomic<bool> invalid{false};
  std::atomic<bool> cancel_validator{false};
  bool validator_cancelled = false;
  {
    // Joined on every way out, the validator told to stop first: an
    // exception from the build (say, memory) must not wait for it.
    std::jthread validator([&] {
      try {
        Verdict verdict = Validate(bytes, options, &cancel_validator);
        if (verdict == Verdict::kInvalid) invalid = true;
        if (verdict == Verdict::kCancelled) validator_cancelled = true;
      } catch (...) {
        invalid = true;
      }
    });
    struct StopFirst {
      std::atomic<bool>& cancel;
      std::jthread& thread;
      ~StopFirst() {
        if (thread.joinable()) {
          cancel = true;
          thread.join();
        }
      }
    } stop_first{cancel_validator, validator};
    FrontEndOptions build_options = options;
    build_options.schema_xsd = {};
    DiagnosticList built_report;
    DiagnosticList then_report;
    std::optional<Plan> plan =
        ParseCancellable(bytes, path, build_options, built_report, &invalid,
                         /*accepted=*/true);
    // A build that stopped at a limit is not kept whatever the schema
    // says (the reference stops there too, having reported what comes
    // before it): the validator's answer is not worth waiting for, and on
    // a hostile document (100,000 levels deep) it would take minutes.
    const bool stopped = !plan || HasCode(built_report, Code::kLimitExceeded);
    const bool clean = plan && !built_report.HasErrors();
    if (clean && !invalid) then(*plan, then_report);
    if (stopped) cancel_validator = true;
    validator.join();
    if (!stopped && !invalid) {
      Replay(built_report, sink);
      Replay(then_report, sink);
      LoadResult result;
      result.plan = std::move(plan);
      result.then_ran = clean;
      return result;
    }
  }
  LoadResult result = reference();
  result.validator_cancelled = validator_cancelled;
  return result;
}

LoadResult LoadPlanFile(const std::string& path, const FrontEndOptions& options,
                        DiagnosticSink& sink) {
  std::string bytes;
  if (auto early = ReadPlanBytes(path, options, sink, bytes))
    return std::move(*early);
  LoadResult result;
  result.plan = ParsePlan(bytes, path, options, sink);
  return result;
}

}  // namespace biimaps
