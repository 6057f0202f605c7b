#include "lint/rule_registry.h"

#include "core/rule_ids.h"
#include "lint/rules/rules.h"

namespace sc::lint {

std::vector<std::unique_ptr<Rule>> make_all_rules() {
  std::vector<std::unique_ptr<Rule>> r;
  // Single-stage rules
  r.push_back(make_missing_version_rule());
  r.push_back(make_deprecated_builtin_rule());
  r.push_back(make_pow_unclamped_base_rule());
  r.push_back(make_constant_nan_inf_rule());
  r.push_back(make_float_equality_rule());
  r.push_back(make_integer_division_rule());
  r.push_back(make_loop_unbounded_rule());
  r.push_back(make_loop_bound_too_large_rule());
  r.push_back(make_read_before_write_rule());
  r.push_back(make_unused_uniform_rule());
  // Lighting heuristics
  r.push_back(make_reflect_light_direction_rule());
  r.push_back(make_unnormalized_direction_rule());
  r.push_back(make_spotlight_cutoff_angle_rule());
  r.push_back(make_normal_matrix_rule());
  r.push_back(make_vertex_input_location_rule());
  // Vertex/fragment interface (pairs)
  r.push_back(make_interface_input_not_written_rule());
  r.push_back(make_interface_mismatch_rule());
  r.push_back(make_unused_vertex_output_rule());
  r.push_back(make_texture_coordinates_rule());
  // Case bindings (--cases)
  r.push_back(make_case_uniform_undeclared_rule());
  r.push_back(make_case_uniform_unbound_rule());
  r.push_back(make_case_value_type_rule());
  return r;
}

const std::vector<ToolFindingInfo>& tool_finding_ids() {
  static const std::vector<ToolFindingInfo> ids{
      {rule_id::kCompile, Severity::error, "glslang compile error or warning"},
      {rule_id::kLink, Severity::error, "glslang link error"},
      {rule_id::kMesaCompile, Severity::error, "Mesa compile error or warning (--mesa)"},
      {rule_id::kMesaLink, Severity::error, "Mesa link error or warning (--mesa)"},
      {rule_id::kInclude, Severity::error, "an #include that cannot be found or read"},
      {rule_id::kConfig, Severity::error, "a lint configuration file that cannot be read"},
      {rule_id::kConfigSyntax, Severity::error, "a lint configuration file that is not YAML"},
      {rule_id::kConfigInvalid, Severity::error, "a lint configuration file with aliases of itself or nested too deeply"},
      {rule_id::kConfigType, Severity::error, "a value of the wrong kind in a lint configuration file"},
      {rule_id::kConfigValue, Severity::error, "a severity or GLSL version in a lint configuration file that does not exist"},
      {rule_id::kConfigUnknownKey, Severity::error, "a key or rule id a lint configuration file cannot have"},
      {rule_id::kConfigDuplicate, Severity::error, "a key given twice in a lint configuration file"},
      {rule_id::kIo, Severity::error, "a file that cannot be read"},
      {rule_id::kStage, Severity::error, "a file whose shader stage cannot be told from its name"},
      {rule_id::kTarget, Severity::warning,
       "Vulkan GLSL linted as OpenGL GLSL: glslang accepts it for Vulkan only, so it was not checked (--target vulkan "
       "checks it)"},
      {rule_id::kProgram, Severity::note,
       "a file without main(), one of several shader objects of a stage: the rules that need the whole program "
       "did not run on it"},
      {rule_id::kSyntax, Severity::note,
       "the linter's own GLSL parser could not read all of a stage, so the rules that need its syntax tree were "
       "skipped (the note says where it stopped)"},
  };
  return ids;
}

std::vector<RuleInfo> all_rule_infos(bool include_tool_ids) {
  std::vector<RuleInfo> out;
  for (const auto& r : make_all_rules()) out.push_back({r->id(), r->default_severity(), r->doc(), r->help()});
  if (include_tool_ids)
    for (const auto& t : tool_finding_ids()) out.push_back({t.id, t.severity, t.doc, t.doc});
  return out;
}

}  // namespace sc::lint
