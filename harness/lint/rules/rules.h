// One factory per rule, each defined in its own file in this folder. The list that
// registers them (in order) is rule_registry.cpp; nothing registers itself.
#pragma once
#include <memory>

#include "lint/rule.h"

namespace sc::lint {

std::unique_ptr<Rule> make_missing_version_rule();
std::unique_ptr<Rule> make_deprecated_builtin_rule();
std::unique_ptr<Rule> make_pow_unclamped_base_rule();
std::unique_ptr<Rule> make_constant_nan_inf_rule();
std::unique_ptr<Rule> make_float_equality_rule();
std::unique_ptr<Rule> make_integer_division_rule();
std::unique_ptr<Rule> make_loop_unbounded_rule();
std::unique_ptr<Rule> make_loop_bound_too_large_rule();
std::unique_ptr<Rule> make_read_before_write_rule();
std::unique_ptr<Rule> make_unused_uniform_rule();
std::unique_ptr<Rule> make_interface_input_not_written_rule();
std::unique_ptr<Rule> make_interface_mismatch_rule();
std::unique_ptr<Rule> make_unused_vertex_output_rule();
std::unique_ptr<Rule> make_reflect_light_direction_rule();
std::unique_ptr<Rule> make_unnormalized_direction_rule();
std::unique_ptr<Rule> make_spotlight_cutoff_angle_rule();
std::unique_ptr<Rule> make_texture_coordinates_rule();
std::unique_ptr<Rule> make_normal_matrix_rule();
std::unique_ptr<Rule> make_vertex_input_location_rule();
std::unique_ptr<Rule> make_case_uniform_undeclared_rule();
std::unique_ptr<Rule> make_case_uniform_unbound_rule();
std::unique_ptr<Rule> make_case_value_type_rule();

}  // namespace sc::lint
