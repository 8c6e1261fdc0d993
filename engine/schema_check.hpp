// Validation of a behaviour file against schemas/behavior.schema.json (JSON Schema draft-07),
// the same schema editors use through the yaml-language-server modeline.
#pragma once

#include <string>

#include "engine/diagnostic.hpp"

namespace activa {

void validate_behavior_schema(const std::string& yaml_text, const std::string& file, Diagnostics& diags);

}  // namespace activa
