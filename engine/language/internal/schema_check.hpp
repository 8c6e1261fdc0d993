// Validation of a behaviour file against schemas/behavior.schema.json (JSON Schema draft-07),
// the same schema editors use through the yaml-language-server modeline.
#pragma once

#include <string>

#include "engine/files/diagnostic.hpp"

namespace YAML {
class Node;
}

namespace activa {

// Adds one diagnostic per schema violation, at the offending key or value and naming it. A YAML
// syntax error adds nothing (the parser reports it); an unreadable schema adds one warning.
void validate_behavior_schema(const std::string& yaml_text, const std::string& file, Diagnostics& diags);
// The same for a document already loaded from `yaml_text` (the text places empty values), so a
// caller that parses it anyway loads it once.
void validate_behavior_schema(const YAML::Node& root, const std::string& yaml_text, const std::string& file,
                              Diagnostics& diags);

}  // namespace activa
