#include "lint/frontend/ast.h"

namespace sc::lint {

const char* op_text(Op op) {
  switch (op) {
    case Op::add: return "+";
    case Op::sub: return "-";
    case Op::mul: return "*";
    case Op::div: return "/";
    case Op::mod: return "%";
    case Op::shl: return "<<";
    case Op::shr: return ">>";
    case Op::lt: return "<";
    case Op::gt: return ">";
    case Op::le: return "<=";
    case Op::ge: return ">=";
    case Op::eq: return "==";
    case Op::ne: return "!=";
    case Op::bit_and: return "&";
    case Op::bit_xor: return "^";
    case Op::bit_or: return "|";
    case Op::log_and: return "&&";
    case Op::log_xor: return "^^";
    case Op::log_or: return "||";
    case Op::neg: return "-";
    case Op::plus: return "+";
    case Op::log_not: return "!";
    case Op::bit_not: return "~";
    case Op::pre_inc: case Op::post_inc: return "++";
    case Op::pre_dec: case Op::post_dec: return "--";
    case Op::assign: return "=";
    case Op::add_assign: return "+=";
    case Op::sub_assign: return "-=";
    case Op::mul_assign: return "*=";
    case Op::div_assign: return "/=";
    case Op::mod_assign: return "%=";
    case Op::shl_assign: return "<<=";
    case Op::shr_assign: return ">>=";
    case Op::and_assign: return "&=";
    case Op::xor_assign: return "^=";
    case Op::or_assign: return "|=";
    case Op::none: break;
  }
  return "";
}

}  // namespace sc::lint
