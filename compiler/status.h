// SPDX-License-Identifier: Apache-2.0
// How a library call says that the environment failed it: a file could
// not be read or written, Graphviz could not render, a plan could not be
// encoded, a key file is not one, an option's value is unusable. Kept apart
// from diagnostics (compiler/diagnostic.h): a diagnostic is about the input and
// goes to a sink, located; a Status is about the call and is returned, so that
// a caller cannot drop it ([[nodiscard]]). docs/design.md, "Error handling".
//
//   Status s = WriteFileAtomically(path, bytes);
//   if (!s.ok()) io.err << "error: " << s.message() << '\n';
//
//   StatusOr<EncodedPlan> written = WriteBinaryPlan(plan);
//   if (!written.ok()) return written.status();
//   Use(written->bytes);
#ifndef BIIMAPS_COMPILER_STATUS_H_
#define BIIMAPS_COMPILER_STATUS_H_

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>

namespace biimaps {

// What kind of failure; callers that only print the message ignore it.
enum class StatusCode : uint8_t {
  kOk,
  kIoError,          // reading or writing a file
  kRenderError,      // Graphviz failed (render/graphviz_renderer.h)
  kEncodeError,      // the plan cannot be held by the binary format
  kBadFormat,        // a file's text is not what it should be (key files)
  kInvalidArgument,  // an option's value is not one the call can use
};

class [[nodiscard]] Status {
 public:
  // Success.
  Status() = default;
  // A failure. REQUIRES: code != kOk; `message` says what failed and why
  // ("cannot open 'x.xml': No such file or directory"), printed as is.
  Status(StatusCode code, std::string message)
      : code_(code), message_(std::move(message)) {}

  [[nodiscard]] bool ok() const { return code_ == StatusCode::kOk; }
  [[nodiscard]] StatusCode code() const { return code_; }
  // Empty on success.
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status IoFailure(std::string message) {
  return {StatusCode::kIoError, std::move(message)};
}

[[noreturn]] inline void StatusOrHasNoValue(const Status& status) {
  std::fprintf(stderr, "biimaps: read the value of a failed StatusOr: %s\n",
               status.message().c_str());
  std::abort();
}

// A value, or the Status that says why there is none.
//
// Reading the value of a failed result is a bug in the caller, never a
// way to learn anything: value(), operator* and operator-> check ok() in
// every build (the check is one compare) and, when there is no value,
// print the status' message to stderr and abort(). So a forgotten ok()
// check fails loudly at the read, under any build type and any sanitizer,
// instead of reading bytes that are not there. Check ok() first, or use
// value_or().
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  // NOLINTNEXTLINE(google-explicit-constructor): `return value;` reads well
  StatusOr(T value) : value_(std::move(value)) {}
  // REQUIRES: !status.ok().
  // NOLINTNEXTLINE(google-explicit-constructor): `return status;` likewise
  StatusOr(Status status) : status_(std::move(status)) {}

  [[nodiscard]] bool ok() const { return value_.has_value(); }
  // Ok (an empty message) when there is a value.
  [[nodiscard]] const Status& status() const { return status_; }

  // REQUIRES: ok(); checked (see above).
  [[nodiscard]] T& value() & { return Checked(); }
  [[nodiscard]] const T& value() const& { return Checked(); }
  [[nodiscard]] T&& value() && { return std::move(Checked()); }
  T& operator*() & { return Checked(); }
  const T& operator*() const& { return Checked(); }
  T&& operator*() && { return std::move(Checked()); }
  T* operator->() { return &Checked(); }
  const T* operator->() const { return &Checked(); }
  // The value, or `fallback` when there is none (never aborts).
  template <typename U>
  [[nodiscard]] T value_or(U&& fallback) const& {
    return ok() ? *value_ : static_cast<T>(std::forward<U>(fallback));
  }

 private:
  [[nodiscard]] T& Checked() {
    if (!value_) StatusOrHasNoValue(status_);
    return *value_;
  }
  [[nodiscard]] const T& Checked() const {
    if (!value_) StatusOrHasNoValue(status_);
    return *value_;
  }

  Status status_;
  std::optional<T> value_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_STATUS_H_
