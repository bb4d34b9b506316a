#pragma once
// The text header and trailer of the recorded streams: `key: value` lines
// (schema_lines.hpp), their errors saying "stream header".
#include <string>
#include <string_view>
#include <utility>

#include "dcabot/common/schema_lines.hpp"

namespace dcabot::experiment {

class HeaderFields : public schema::LineFields {
 public:
  HeaderFields(std::string_view text, std::string name)
      : LineFields(text, std::move(name), "stream header") {}
};

}  // namespace dcabot::experiment
