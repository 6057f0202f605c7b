# sc_lint: the linter. Its rules read its own GLSL front end (frontend/: preprocessor,
# parser, types, constant folding); glslang (the only user of it, through its public
# API) gives compile and link errors and reflection. GL-free: --mesa loads libOSMesa
# at run time with dlopen, so nothing here links GL or image libraries.
add_library(sc_lint STATIC
  frontend/ast.cpp
  frontend/ast_dump.cpp
  frontend/preprocessor.cpp
  frontend/builtins.cpp
  frontend/constant_folding.cpp
  frontend/parser.cpp
  frontend/parse_declarations.cpp
  frontend/parse_statements.cpp
  frontend/parse_expressions.cpp
  frontend/expression_types.cpp
  lint.cpp
  finding_list.cpp
  stage.cpp
  source.cpp
  compiler.cpp
  glslang_child.cpp
  rule.cpp
  binding_context.cpp
  ast_util.cpp
  value_flow.cpp
  interface.cpp
  rule_registry.cpp
  suppress.cpp
  config.cpp
  mesa_check.cpp
  rules/missing_version.cpp
  rules/deprecated_builtin.cpp
  rules/pow_unclamped_base.cpp
  rules/constant_nan_inf.cpp
  rules/float_equality.cpp
  rules/integer_division.cpp
  rules/loop_unbounded.cpp
  rules/loop_bound_too_large.cpp
  rules/read_before_write.cpp
  rules/unused_uniform.cpp
  rules/reflect_light_direction.cpp
  rules/unnormalized_direction.cpp
  rules/normal_matrix.cpp
  rules/vertex_input_location.cpp
  rules/interface_input_not_written.cpp
  rules/interface_mismatch.cpp
  rules/unused_vertex_output.cpp
  rules/case_uniform_undeclared.cpp
  rules/case_uniform_unbound.cpp
  rules/case_value_type.cpp
  rules/binding_util.cpp
  rules/spotlight_cutoff_angle.cpp
  rules/texture_coordinates.cpp)
# Headers are included as "lint/..."; harness/ is on sc_core's public include path.
# glslang is private: only compiler.cpp includes it (its public headers), no header of ours does.
target_link_libraries(sc_lint
  PUBLIC sc_core sc_cases sc_binding
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits yaml-cpp::yaml-cpp nlohmann_json::nlohmann_json
          ${CMAKE_DL_LIBS})
