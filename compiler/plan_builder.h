// SPDX-License-Identifier: Apache-2.0
// Builds the plan IR from a stream of XML element events. Knows the plan
// language but not the XML parser: the front end (xml_frontend.cc) feeds
// it from xerces-c SAX2, tests may feed it directly.
//
// Phase 1 findings (limits, format) go to the sink at once; phase 2
// findings (names, refs, ids: BIM101-BIM110) are held until Finish(),
// which reports them only if the caller says phase 1 was clean.
#ifndef BIIMAPS_COMPILER_PLAN_BUILDER_H_
#define BIIMAPS_COMPILER_PLAN_BUILDER_H_

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/xml_frontend.h"

namespace biimaps {

struct XmlAttribute {
  std::string_view name;
  std::string_view value;
};

// Where an element is; attribute positions are computed on demand.
class ElementSite {
 public:
  virtual ~ElementSite() = default;
  [[nodiscard]] virtual SourceLoc loc() const = 0;
  // The position of attribute `name` in the start tag, or loc() when it
  // is not written there (a schema default).
  [[nodiscard]] virtual SourceLoc AttributeLoc(std::string_view name) const = 0;
};

class PlanBuilder {
 public:
  enum class Status : uint8_t {
    kContinue,
    kStop,  // a limit or the format version stopped the build (reported)
  };

  PlanBuilder(std::string file, const FrontEndLimits& limits,
              DiagnosticSink& sink);
  ~PlanBuilder();
  PlanBuilder(const PlanBuilder&) = delete;
  PlanBuilder& operator=(const PlanBuilder&) = delete;

  // Reserves storage for a document of this size (a hint only).
  void ReserveFor(size_t document_bytes);

  Status StartElement(std::string_view name,
                      std::span<const XmlAttribute> attributes,
                      const ElementSite& site);
  void EndElement();

  // True once the root element announced an unsupported format (BIM005
  // was reported): earlier schema errors are moot then.
  [[nodiscard]] bool unsupported_format() const;

  // Resolves names and allocates ids. When `phase1_clean`, reports the
  // phase 2 findings and returns the plan; otherwise returns nullopt.
  std::optional<Plan> Finish(bool phase1_clean);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_PLAN_BUILDER_H_
