// Reads a DualSPHysics-format case (_Def.xml) into a validated CaseDef.
// Every problem throws CaseError naming file, line, element, attribute and the allowed values;
// unknown but harmless things (parameter keys, elements) become CaseDef::warnings.
#pragma once
#include <string>

#include "case/case_def.h"

namespace fsph {

CaseDef read_case(const std::string& path);
// Same, from text in memory; name_for_errors stands for the file name in messages and CaseDef::name.
CaseDef read_case_string(const std::string& xml, const std::string& name_for_errors);

}  // namespace fsph
