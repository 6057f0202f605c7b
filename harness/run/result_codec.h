// The worker -> parent message: a CaseResult in a compact binary form. Both ends
// are the same executable (workers are forked, never exec'd), so the layout is
// private to this file and changes with it; reports (JSON, JUnit...) are a
// separate concern, so a report field can change without touching the protocol.
// Decoding checks every length against the message: a worker that was killed
// half-way, or whose memory a shader corrupted, yields false, never a crash.
#pragma once
#include <string>

#include "run/case_result.h"

namespace sc {

std::string encode_result(const CaseResult& r);
bool decode_result(const std::string& bytes, CaseResult& out, std::string& error);

}  // namespace sc
