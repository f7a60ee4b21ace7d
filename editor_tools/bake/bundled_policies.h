#pragma once
// The bundled default policies (samples/policies/sa.json and oa.json), compiled into the
// tools so that a bake works from any folder and from an installed sgrl.

#include <string_view>

#include "sgrl/mdp.h"

namespace sgrl::tools {

/// The JSON text of the bundled policy for mdp.
std::string_view bundledPolicyJson(MdpKind mdp);
/// Where it came from in the source tree, e.g. "samples/policies/sa.json".
const char* bundledPolicyName(MdpKind mdp);

}  // namespace sgrl::tools
