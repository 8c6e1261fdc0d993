#include "engine/schema_check.hpp"

namespace activa {

// TODO(schema): valijson validation; until then the parser's structural checks apply.
void validate_behavior_schema(const std::string&, const std::string&, Diagnostics&) {}

}  // namespace activa
