#pragma once
// The text of a model file, checked as YAML before OpenCV's parser sees it:
// FileStorage's YAML reader (OpenCV 4.6) loops forever on some malformed
// input (found by fuzz/mlp_model_fuzz), so only well-formed YAML reaches it.
#include <cstdint>
#include <filesystem>
#include <string>

namespace dcabot::classify::detail {

/// The bytes of `file`; InputError naming it when it cannot be read or is
/// larger than any model dcabot writes (kMaxModelBytes).
/// `what` names the kind of model in the messages.
std::string read_model_file(const std::filesystem::path& file,
                            const std::string& what = "MLP model");

/// InputError `name:line:column: reason` unless `text` opens with OpenCV's
/// `%YAML:1.0` line and the rest is one well-formed YAML mapping.
void check_model_text(const std::string& text, const std::string& name,
                      const std::string& what = "MLP model");

inline constexpr std::uintmax_t kMaxModelBytes = 64U << 20U;

}  // namespace dcabot::classify::detail
