// SPDX-License-Identifier: Apache-2.0
// Cancellation of a request while it runs ($/cancelRequest,
// docs/editors.md "Cancellation"): the server's reader thread sets a flag
// that the long loops of a request (references, rename, symbols,
// formatting) read through a token, and the request then ends by throwing
// Cancelled, answered with RequestCancelled (-32800).
#ifndef BIIMAPS_LSP_CANCEL_H_
#define BIIMAPS_LSP_CANCEL_H_

#include <atomic>
#include <exception>

namespace biimaps::lsp {

// Thrown by CancelToken::Check once the request was cancelled.
struct Cancelled : std::exception {
  [[nodiscard]] const char* what() const noexcept override {
    return "cancelled";
  }
};

// A view of one request's cancellation flag; the default token is never
// cancelled. The flag must outlive the token. Reading it is one relaxed
// atomic load, cheap enough for every iteration of a loop.
class CancelToken {
 public:
  CancelToken() = default;
  explicit CancelToken(const std::atomic<bool>* flag) : flag_(flag) {}

  [[nodiscard]] bool cancelled() const {
    return flag_ != nullptr && flag_->load(std::memory_order_relaxed);
  }
  // Throws Cancelled when cancelled.
  void Check() const {
    if (cancelled()) throw Cancelled();
  }

 private:
  const std::atomic<bool>* flag_ = nullptr;
};

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_CANCEL_H_
