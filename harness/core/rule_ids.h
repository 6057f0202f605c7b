// Every rule id a Diagnostic can carry, in one place. Ids are stable kebab-case
// names that users put in suppressions (NOLINT(rule)), configuration files, CI
// filters and docs: never rename one. Code compares and sets ids only through
// these constants, so a typo is a compile error and `grep kName` finds every use.
#pragma once
#include <string_view>

namespace sc::rule_id {

// Tool findings: problems reading, compiling or linking what the user gave (not lint rules).
inline constexpr const char kUsage[] = "usage";             // a command line or input that cannot be used
inline constexpr const char kIo[] = "io";                   // a file that cannot be read
inline constexpr const char kStage[] = "stage";             // a file whose shader stage cannot be told
inline constexpr const char kInclude[] = "include";         // an #include that cannot be found or read
inline constexpr const char kConfig[] = "config";           // a problem in a lint configuration file
inline constexpr const char kCompile[] = "compile";         // glslang's or the driver's compile message
inline constexpr const char kLink[] = "link";               // glslang's or the driver's link message
inline constexpr const char kMesaCompile[] = "mesa-compile"; // Mesa's compile message (lint --mesa)
inline constexpr const char kMesaLink[] = "mesa-link";      // Mesa's link message (lint --mesa)
inline constexpr const char kSyntax[] = "syntax";           // the front end could not read all of a stage
inline constexpr const char kTarget[] = "target";           // a shader for another API (Vulkan GLSL) than it is checked for
inline constexpr const char kProgram[] = "program";         // lint: what the linter could not know of a shader's program
inline constexpr const char kOutput[] = "output";           // an output file that could not be written
inline constexpr const char kCrossCheck[] = "cross-check";  // run --cross-check: the two renderers disagree
inline constexpr const char kVerifyGolden[] = "verify-golden"; // verify-golden: a golden differs from the CPU reference
inline constexpr const char kAccuracyOutcome[] = "accuracy-outcome"; // how an accuracy job ended (mutate, sweep; written and read by accuracy/job_outcome)

// Case files (cases/). The YAML reader (cases/yaml_reader.h) forms `<kind>-invalid`, `-type`, `-duplicate`,
// `-unknown-key`, `-syntax` for each file kind (case, assignment, config); the case and assignment ones are here.
inline constexpr const char kCaseYaml[] = "case-yaml";      // not YAML
inline constexpr const char kCaseInvalid[] = "case-invalid"; // a YAML structure no case can have (aliases, depth)
inline constexpr const char kCaseType[] = "case-type";      // a value of the wrong kind
inline constexpr const char kCaseValue[] = "case-value";    // a value out of range
inline constexpr const char kCaseUnknownKey[] = "case-unknown-key"; // a key no case has (with a did-you-mean)
inline constexpr const char kCaseDuplicate[] = "case-duplicate"; // a key or case given twice
inline constexpr const char kCaseMissingKey[] = "case-missing-key"; // a required key missing
inline constexpr const char kCaseMissingFile[] = "case-missing-file"; // a shader or golden that does not exist
inline constexpr const char kCaseGoldenUnreadable[] = "case-golden-unreadable"; // a golden that cannot be decoded
inline constexpr const char kNoCases[] = "no-cases";        // a folder with no case file
inline constexpr const char kCaseXpass[] = "case-xpass";    // a case marked `expect: fail` that passes
inline constexpr const char kCaseUnsupported[] = "case-unsupported"; // a case whose requirements the renderer does not meet

// Lint configuration files (.shadercheck-lint.yaml, lint/config.cpp), read through cases/yaml_reader.h.
inline constexpr const char kConfigSyntax[] = "config-syntax"; // not YAML
inline constexpr const char kConfigInvalid[] = "config-invalid"; // a YAML structure no config can have (aliases, depth)
inline constexpr const char kConfigType[] = "config-type";  // a value of the wrong kind
inline constexpr const char kConfigValue[] = "config-value"; // a severity or version that does not exist
inline constexpr const char kConfigUnknownKey[] = "config-unknown-key"; // a key no config has, or an unknown rule id
inline constexpr const char kConfigDuplicate[] = "config-duplicate"; // a key given twice

// Binding a case's values to the program's uniforms (render/uniform_binder.h).
inline constexpr const char kUniformType[] = "uniform-type"; // a case value that does not fit its uniform's type
inline constexpr const char kUnboundUniform[] = "unbound-uniform"; // an active uniform the case gives no value
inline constexpr const char kUnusedBinding[] = "unused-binding"; // a case value for a uniform the program does not use

// Lint rules (lint/rules/, one file each, listed in lint/rule_registry.cpp).
inline constexpr const char kMissingVersion[] = "missing-version";
inline constexpr const char kDeprecatedBuiltin[] = "deprecated-builtin";
inline constexpr const char kPowUnclampedBase[] = "pow-unclamped-base";
inline constexpr const char kConstantNanInf[] = "constant-nan-inf";
inline constexpr const char kFloatEquality[] = "float-equality";
inline constexpr const char kIntegerDivision[] = "integer-division";
inline constexpr const char kLoopUnbounded[] = "loop-unbounded";
inline constexpr const char kLoopBoundTooLarge[] = "loop-bound-too-large";
inline constexpr const char kReadBeforeWrite[] = "read-before-write";
inline constexpr const char kUnusedUniform[] = "unused-uniform";
inline constexpr const char kReflectLightDirection[] = "reflect-light-direction";
inline constexpr const char kNormalMatrix[] = "normal-matrix";
inline constexpr const char kVertexInputLocation[] = "vertex-input-location";
inline constexpr const char kInterfaceInputNotWritten[] = "interface-input-not-written";
inline constexpr const char kInterfaceMismatch[] = "interface-mismatch";
inline constexpr const char kUnusedVertexOutput[] = "unused-vertex-output";
inline constexpr const char kCaseUniformUndeclared[] = "case-uniform-undeclared";
inline constexpr const char kCaseUniformUnbound[] = "case-uniform-unbound";
inline constexpr const char kCaseValueType[] = "case-value-type";
inline constexpr const char kSpotlightCutoffAngle[] = "spotlight-cutoff-angle";
inline constexpr const char kTextureCoordinates[] = "texture-coordinates";
inline constexpr const char kUnnormalizedDirection[] = "unnormalized-direction";

// Assignments (grade/assignment_loader.cpp).
inline constexpr const char kAssignmentSyntax[] = "assignment-syntax"; // not YAML
inline constexpr const char kAssignmentInvalid[] = "assignment-invalid"; // a YAML structure no assignment can have
inline constexpr const char kAssignmentType[] = "assignment-type"; // a value of the wrong kind
inline constexpr const char kAssignmentMissingKey[] = "assignment-missing-key"; // a required key missing
inline constexpr const char kAssignmentMissingFile[] = "assignment-missing-file"; // a case or starter file that does not exist
inline constexpr const char kAssignmentCaseInvalid[] = "assignment-case-invalid"; // a case file of the assignment that does not load
inline constexpr const char kAssignmentUnknownKey[] = "assignment-unknown-key"; // a key no assignment has

// Grading (grade/): a submission's files, and what a failing image looks like.
inline constexpr const char kGradeIo[] = "grade-io";        // an output of grade that cannot be written
inline constexpr const char kGradeLimits[] = "grade-limits"; // the grader's limits stop the reference shaders
inline constexpr const char kGradeUnknownExercise[] = "grade-unknown-exercise"; // --exercise (or PrairieLearn's params) names no exercise
inline constexpr const char kGradePlatformData[] = "grade-platform-data"; // PrairieLearn's data.json unreadable, or its params wrong
inline constexpr const char kGradeMissingFile[] = "grade-missing-file"; // no file of the exercise found
inline constexpr const char kGradeAmbiguousFile[] = "grade-ambiguous-file"; // several files match one stage
inline constexpr const char kGradeUnreadableFile[] = "grade-unreadable-file"; // a file that cannot be read
inline constexpr const char kGradeEmptyFile[] = "grade-empty-file"; // an empty file
inline constexpr const char kGradeNotText[] = "grade-not-text"; // a binary file
inline constexpr const char kGradeNotUtf8[] = "grade-not-utf8"; // a file that is not UTF-8 (graded as cleaned)
inline constexpr const char kGradeTooManyFiles[] = "grade-too-many-files"; // a submission over the file limit
inline constexpr const char kGradeBadArchive[] = "grade-bad-archive"; // a zip that cannot be read
inline constexpr const char kGradeSkipped[] = "grade-skipped"; // an entry of the submissions folder that is not a student
inline constexpr const char kGradeInclude[] = "grade-include"; // #include in a submission
inline constexpr const char kGradeConstantRender[] = "grade-constant-render"; // a blank or constant render: earns nothing
inline constexpr const char kGradeFlatObject[] = "grade-flat-object"; // the object is one colour where shading is expected
inline constexpr const char kGradeDarker[] = "grade-darker"; // where it differs, darker than expected
inline constexpr const char kGradeBrighter[] = "grade-brighter"; // where it differs, brighter than expected
inline constexpr const char kGradeColour[] = "grade-colour"; // about as bright, wrong hue
inline constexpr const char kGradeShape[] = "grade-shape";  // coverage differs (object vs background)
inline constexpr const char kGradeInterface[] = "grade-interface"; // uniforms that do not fit the lab's
inline constexpr const char kGradeMemory[] = "grade-memory"; // out of memory twice, caches dropped

// Explanations (explain/): `cause-<term>` names the term a failing image gets wrong (explain/cause_names.h).
inline constexpr const char kCauseNone[] = "cause-none";    // no single likely cause

// The families by prefix: `grade-` (grade's own findings) and `cause-<term>`
// (explain: "cause-specular" names the specular term).
inline constexpr std::string_view kGradePrefix = "grade-";
inline constexpr std::string_view kCausePrefix = "cause-";

inline bool in_family(std::string_view rule, std::string_view prefix) { return rule.substr(0, prefix.size()) == prefix; }
// "cause-specular" -> "specular"; "" for cause-none and for rules outside the family.
inline std::string_view cause_term_of(std::string_view rule) {
  if (!in_family(rule, kCausePrefix) || rule == kCauseNone) return {};
  return rule.substr(kCausePrefix.size());
}

}  // namespace sc::rule_id
