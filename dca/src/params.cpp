#include "dcabot/dca/params.hpp"

#include "dcabot/common/schema_validate.hpp"

namespace dcabot::dca {

void validate_params(const Params& params) { schema::validate(params, "dca"); }

}  // namespace dcabot::dca
