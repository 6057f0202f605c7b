// The term of the lab a name belongs to (lightColor: light-colour, reflectDir: reflection),
// by the handout's names and those students give (`lightDir`, `toLight` have none), and the
// small text helpers the naming shares. Used by cause_names and chapter_names.
#pragma once
#include <string>

namespace sc {
namespace naming {

std::string lower(std::string s);
// Whether `hay` has `needle` (lower case) in it, whatever its case.
bool has(const std::string& hay, const char* needle);
// The term a name (a uniform, a local, an output) belongs to; "" for none.
std::string term_of_name(const std::string& name);
// The places `text` calls a function whose name has "light" in it (`result += CalcPointLight(`),
// not those that declare one (`vec3 CalcPointLight(`): after punctuation or `return`.
int light_calls(const std::string& text);

}  // namespace naming
}  // namespace sc
