#include "lint/frontend/constant_folding.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

namespace sc::lint {

namespace {

using Values = std::vector<double>;

bool plain(const Type& t) { return t.is_basic() && !t.is_array(); }

// One component converted to base `b`; false when the conversion is undefined.
bool convert_component(double v, BaseType from, BaseType b, double& out) {
  switch (b) {
    case BaseType::bool_:
      out = v != 0 ? 1 : 0;
      return true;
    case BaseType::int_:
      if (from == BaseType::uint_) {
        out = static_cast<double>(static_cast<int32_t>(static_cast<uint32_t>(v)));
        return true;
      }
      if (!std::isfinite(v) || v >= 2147483648.0 || v <= -2147483649.0) return false;
      out = std::trunc(v);
      return true;
    case BaseType::uint_:
      if (from == BaseType::int_) {
        out = static_cast<double>(static_cast<uint32_t>(static_cast<int32_t>(v)));
        return true;
      }
      if (!std::isfinite(v) || v >= 4294967296.0 || v <= -1.0) return false;
      out = std::trunc(v);
      return true;
    case BaseType::float_:
    case BaseType::double_:
      out = v;
      return true;
    default:
      return false;
  }
}

std::optional<Constant> as_base(const Constant& c, BaseType b) {
  Constant r{b, {}};
  r.v.resize(c.v.size());
  for (size_t i = 0; i < c.v.size(); ++i)
    if (!convert_component(c.v[i], c.base, b, r.v[i])) return std::nullopt;
  return r;
}

// The value an operand contributes, after the implicit conversion its context applies.
std::optional<Constant> value_of(const Expr* e) {
  if (!e || !e->value) return std::nullopt;
  if (e->converted_to != BaseType::error && e->converted_to != e->value->base) return as_base(*e->value, e->converted_to);
  return e->value;
}

int64_t wrap32(int64_t v, BaseType b) {
  return b == BaseType::uint_ ? static_cast<int64_t>(static_cast<uint32_t>(v))
                              : static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(v)));
}

// Component i of an operand with `n` components, broadcasting scalars.
double at(const Constant& c, size_t i) { return c.v.size() == 1 ? c.v[0] : (i < c.v.size() ? c.v[i] : 0.0); }

std::optional<Constant> arithmetic(Op op, const Constant& a, const Constant& b, const Type& result,
                                   const Type& lt, const Type& rt) {
  BaseType base = result.base;
  Constant r{base, {}};
  size_t n = static_cast<size_t>(result.components());
  bool integer = base == BaseType::int_ || base == BaseType::uint_;
  if (op == Op::mul && (lt.is_matrix() || rt.is_matrix()) && !lt.is_scalar() && !rt.is_scalar()) {
    // Linear algebra: (rows x k) * (k x cols), with vectors as one column (M * v) or one row (v * M).
    int rows = lt.is_matrix() ? lt.rows : 1, k = lt.is_matrix() ? lt.cols : lt.rows;
    int cols = rt.is_matrix() ? rt.cols : 1;
    if (!lt.is_matrix()) {  // v * M: v is 1 x k, M is k x cols
      cols = rt.cols;
      rows = 1;
    }
    r.v.assign(static_cast<size_t>(rows * cols), 0.0);
    for (int c = 0; c < cols; ++c)
      for (int row = 0; row < rows; ++row) {
        double s = 0;
        for (int j = 0; j < k; ++j) {
          double x = lt.is_matrix() ? a.v[static_cast<size_t>(j * lt.rows + row)] : a.v[static_cast<size_t>(j)];
          double y = rt.is_matrix() ? b.v[static_cast<size_t>(c * rt.rows + j)] : b.v[static_cast<size_t>(j)];
          s += x * y;
        }
        r.v[static_cast<size_t>(c * rows + row)] = s;
      }
    return r;
  }
  r.v.resize(n);
  for (size_t i = 0; i < n; ++i) {
    double x = at(a, i), y = at(b, i);
    if (integer) {
      int64_t p = static_cast<int64_t>(x), q = static_cast<int64_t>(y), v = 0;
      switch (op) {
        case Op::add: v = p + q; break;
        case Op::sub: v = p - q; break;
        case Op::mul: v = p * q; break;
        case Op::div:
          if (q == 0) return std::nullopt;
          v = p / q;
          break;
        case Op::mod:
          if (q == 0) return std::nullopt;
          v = p % q;
          break;
        case Op::bit_and: v = p & q; break;
        case Op::bit_or: v = p | q; break;
        case Op::bit_xor: v = p ^ q; break;
        case Op::shl:
          if (q < 0 || q > 31) return std::nullopt;
          v = static_cast<int64_t>(static_cast<uint64_t>(p) << q);
          break;
        case Op::shr:
          if (q < 0 || q > 31) return std::nullopt;
          v = base == BaseType::uint_ ? static_cast<int64_t>(static_cast<uint32_t>(p) >> q) : p >> q;
          break;
        default: return std::nullopt;
      }
      r.v[i] = static_cast<double>(wrap32(v, base));
    } else {
      switch (op) {
        case Op::add: r.v[i] = x + y; break;
        case Op::sub: r.v[i] = x - y; break;
        case Op::mul: r.v[i] = x * y; break;
        case Op::div: r.v[i] = x / y; break;
        default: return std::nullopt;
      }
    }
  }
  return r;
}

std::optional<Constant> binary(const Expr& e) {
  auto a = value_of(e.args[0]), b = value_of(e.args[1]);
  if (!a || !b) return std::nullopt;
  const Type &lt = e.args[0]->type, &rt = e.args[1]->type;
  switch (e.op) {
    case Op::add: case Op::sub: case Op::mul: case Op::div: case Op::mod:
    case Op::bit_and: case Op::bit_or: case Op::bit_xor: case Op::shl: case Op::shr:
      return plain(e.type) ? arithmetic(e.op, *a, *b, e.type, lt, rt) : std::nullopt;
    case Op::lt: case Op::gt: case Op::le: case Op::ge: {
      if (a->v.size() != 1 || b->v.size() != 1) return std::nullopt;
      double x = a->v[0], y = b->v[0];
      bool v = e.op == Op::lt ? x < y : e.op == Op::gt ? x > y : e.op == Op::le ? x <= y : x >= y;
      return Constant{BaseType::bool_, {v ? 1.0 : 0.0}};
    }
    case Op::eq: case Op::ne: {
      if (a->v.size() != b->v.size()) return std::nullopt;
      bool equal = true;
      for (size_t i = 0; i < a->v.size(); ++i) equal = equal && a->v[i] == b->v[i];
      return Constant{BaseType::bool_, {(equal == (e.op == Op::eq)) ? 1.0 : 0.0}};
    }
    case Op::log_and: case Op::log_or: case Op::log_xor: {
      if (a->v.size() != 1 || b->v.size() != 1) return std::nullopt;
      bool x = a->v[0] != 0, y = b->v[0] != 0;
      bool v = e.op == Op::log_and ? x && y : e.op == Op::log_or ? x || y : x != y;
      return Constant{BaseType::bool_, {v ? 1.0 : 0.0}};
    }
    default:
      return std::nullopt;
  }
}

std::optional<Constant> unary(const Expr& e) {
  auto a = value_of(e.args[0]);
  if (!a || !plain(e.type)) return std::nullopt;
  Constant r = *a;
  for (double& v : r.v) {
    switch (e.op) {
      case Op::plus: break;
      case Op::neg:
        v = r.base == BaseType::int_ || r.base == BaseType::uint_
                ? static_cast<double>(wrap32(-static_cast<int64_t>(v), r.base))
                : -v;
        break;
      case Op::log_not: v = v == 0 ? 1 : 0; break;
      case Op::bit_not: v = static_cast<double>(wrap32(~static_cast<int64_t>(v), r.base)); break;
      default: return std::nullopt;  // ++ and -- are not constant expressions
    }
  }
  return r;
}

std::optional<Constant> constructor(const Expr& e) {
  const Type& t = e.type;
  if (!plain(t) || e.args.empty()) return std::nullopt;
  std::vector<std::optional<Constant>> args;
  Values all;
  for (const Expr* a : e.args) {
    args.push_back(value_of(a));
    if (!args.back()) return std::nullopt;
    auto converted = as_base(*args.back(), t.base);
    if (!converted) return std::nullopt;
    all.insert(all.end(), converted->v.begin(), converted->v.end());
  }
  size_t n = static_cast<size_t>(t.components());
  Constant r{t.base, {}};
  const Type& first = e.args[0]->type;
  if (t.is_matrix() && e.args.size() == 1 && first.is_scalar()) {
    r.v.assign(n, 0.0);  // mat3(s): s on the diagonal
    for (int i = 0; i < t.cols && i < t.rows; ++i) r.v[static_cast<size_t>(i * t.rows + i)] = all[0];
    return r;
  }
  if (t.is_matrix() && e.args.size() == 1 && first.is_matrix()) {
    r.v.assign(n, 0.0);  // mat3(mat4): the upper-left part, identity beyond the argument
    for (int c = 0; c < t.cols; ++c)
      for (int row = 0; row < t.rows; ++row) {
        size_t k = static_cast<size_t>(c * t.rows + row);
        if (c < first.cols && row < first.rows) r.v[k] = all[static_cast<size_t>(c * first.rows + row)];
        else r.v[k] = c == row ? 1.0 : 0.0;
      }
    return r;
  }
  if (e.args.size() == 1 && first.is_scalar()) {
    r.v.assign(n, all[0]);  // vec3(s)
    return r;
  }
  if (all.size() < n) return std::nullopt;
  r.v.assign(all.begin(), all.begin() + static_cast<long>(n));
  return r;
}

double length_of(const Constant& c) {
  double s = 0;
  for (double v : c.v) s += v * v;
  return std::sqrt(s);
}

std::optional<Constant> builtin(const Expr& e) {
  std::vector<Constant> a;
  for (const Expr* x : e.args) {
    auto v = value_of(x);
    if (!v) return std::nullopt;
    a.push_back(*v);
  }
  if (!plain(e.type) || a.empty()) return std::nullopt;
  const std::string& f = e.text;
  Constant r{e.type.base, {}};
  size_t n = static_cast<size_t>(e.type.components());
  auto each = [&](const std::function<double(size_t)>& g) {
    r.v.resize(n);
    for (size_t i = 0; i < n; ++i) r.v[i] = g(i);
    return std::optional<Constant>(r);
  };
  constexpr double kPi = 3.14159265358979323846;
  using F1 = double (*)(double);
  static const std::pair<const char*, F1> unary_fns[] = {
      {"sin", [](double x) { return std::sin(x); }},     {"cos", [](double x) { return std::cos(x); }},
      {"tan", [](double x) { return std::tan(x); }},     {"asin", [](double x) { return std::asin(x); }},
      {"acos", [](double x) { return std::acos(x); }},   {"sinh", [](double x) { return std::sinh(x); }},
      {"cosh", [](double x) { return std::cosh(x); }},   {"tanh", [](double x) { return std::tanh(x); }},
      {"asinh", [](double x) { return std::asinh(x); }}, {"acosh", [](double x) { return std::acosh(x); }},
      {"atanh", [](double x) { return std::atanh(x); }}, {"exp", [](double x) { return std::exp(x); }},
      {"log", [](double x) { return std::log(x); }},     {"exp2", [](double x) { return std::exp2(x); }},
      {"log2", [](double x) { return std::log2(x); }},   {"sqrt", [](double x) { return std::sqrt(x); }},
      {"inversesqrt", [](double x) { return 1.0 / std::sqrt(x); }},
      {"floor", [](double x) { return std::floor(x); }}, {"ceil", [](double x) { return std::ceil(x); }},
      {"trunc", [](double x) { return std::trunc(x); }}, {"round", [](double x) { return std::round(x); }},
      {"roundEven", [](double x) { return std::nearbyint(x); }},
      {"fract", [](double x) { return x - std::floor(x); }},
      {"radians", [](double x) { return x * kPi / 180.0; }}, {"degrees", [](double x) { return x * 180.0 / kPi; }},
      {"abs", [](double x) { return std::fabs(x); }},
      {"sign", [](double x) { return static_cast<double>((x > 0) - (x < 0)); }}};
  if (a.size() == 1)
    for (const auto& entry : unary_fns)  // not a structured binding: clang 14 cannot capture one
      if (f == entry.first) return each([&, g = entry.second](size_t i) { return g(at(a[0], i)); });
  if (f == "atan" && a.size() == 1) return each([&](size_t i) { return std::atan(at(a[0], i)); });
  if (f == "atan" && a.size() == 2) return each([&](size_t i) { return std::atan2(at(a[0], i), at(a[1], i)); });
  if (f == "pow" && a.size() == 2) return each([&](size_t i) { return std::pow(at(a[0], i), at(a[1], i)); });
  if (f == "mod" && a.size() == 2)
    return each([&](size_t i) { double x = at(a[0], i), y = at(a[1], i); return x - y * std::floor(x / y); });
  if (f == "min" && a.size() == 2) return each([&](size_t i) { return std::fmin(at(a[0], i), at(a[1], i)); });
  if (f == "max" && a.size() == 2) return each([&](size_t i) { return std::fmax(at(a[0], i), at(a[1], i)); });
  if (f == "clamp" && a.size() == 3)
    return each([&](size_t i) { return std::fmin(std::fmax(at(a[0], i), at(a[1], i)), at(a[2], i)); });
  if (f == "mix" && a.size() == 3 && e.args[2]->type.base != BaseType::bool_)
    return each([&](size_t i) { double t = at(a[2], i); return at(a[0], i) * (1 - t) + at(a[1], i) * t; });
  if (f == "step" && a.size() == 2) return each([&](size_t i) { return at(a[1], i) < at(a[0], i) ? 0.0 : 1.0; });
  if (f == "smoothstep" && a.size() == 3)
    return each([&](size_t i) {
      double e0 = at(a[0], i), e1 = at(a[1], i);
      double t = std::fmin(std::fmax((at(a[2], i) - e0) / (e1 - e0), 0.0), 1.0);
      return t * t * (3 - 2 * t);
    });
  if (f == "length" && a.size() == 1) return each([&](size_t) { return length_of(a[0]); });
  if (f == "distance" && a.size() == 2 && a[0].v.size() == a[1].v.size()) {
    Constant d = a[0];
    for (size_t i = 0; i < d.v.size(); ++i) d.v[i] -= a[1].v[i];
    return each([&](size_t) { return length_of(d); });
  }
  if (f == "dot" && a.size() == 2 && a[0].v.size() == a[1].v.size()) {
    double s = 0;
    for (size_t i = 0; i < a[0].v.size(); ++i) s += a[0].v[i] * a[1].v[i];
    return each([&](size_t) { return s; });
  }
  if (f == "normalize" && a.size() == 1) {
    double len = length_of(a[0]);  // 0 for a zero vector: 0/0 is NaN
    return each([&](size_t i) { return at(a[0], i) / len; });
  }
  if (f == "cross" && a.size() == 2 && a[0].v.size() == 3 && a[1].v.size() == 3) {
    const Values &x = a[0].v, &y = a[1].v;
    r.v = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    return r;
  }
  if (f == "reflect" && a.size() == 2 && a[0].v.size() == a[1].v.size()) {
    double d = 0;
    for (size_t i = 0; i < a[0].v.size(); ++i) d += a[0].v[i] * a[1].v[i];
    return each([&](size_t i) { return at(a[0], i) - 2 * d * at(a[1], i); });
  }
  return std::nullopt;
}

}  // namespace

std::optional<Constant> convert_constant(const Constant& c, const Type& to) {
  if (!plain(to) || static_cast<size_t>(to.components()) != c.v.size()) return std::nullopt;
  return as_base(c, to.base);
}

std::optional<Constant> fold(const Expr& e) {
  if (!plain(e.type)) return std::nullopt;
  std::optional<Constant> r;
  switch (e.kind) {
    case ExprKind::name:
      if (e.symbol && e.symbol->value) r = e.symbol->value;
      break;
    case ExprKind::unary:
      r = unary(e);
      break;
    case ExprKind::binary:
      r = binary(e);
      break;
    case ExprKind::ternary:
      if (auto c = value_of(e.args[0]); c && c->v.size() == 1) r = value_of(e.args[c->v[0] != 0 ? 1 : 2]);
      break;
    case ExprKind::call:
      if (e.call == CallKind::constructor) r = constructor(e);
      else if (e.call == CallKind::builtin) r = builtin(e);
      break;
    case ExprKind::swizzle:
      if (auto base = value_of(e.args[0])) {
        Constant s{base->base, {}};
        for (int k : e.swizzle) {
          if (k < 0 || static_cast<size_t>(k) >= base->v.size()) return std::nullopt;
          s.v.push_back(base->v[static_cast<size_t>(k)]);
        }
        r = s;
      }
      break;
    case ExprKind::index: {
      auto base = value_of(e.args[0]);
      auto index = value_of(e.args[1]);
      const Type& bt = e.args[0]->type;
      if (!base || !index || index->v.size() != 1 || bt.is_array()) break;
      double i = index->v[0];
      size_t width = bt.is_matrix() ? static_cast<size_t>(bt.rows) : 1;
      if (!(i >= 0) || i * static_cast<double>(width) >= static_cast<double>(base->v.size())) break;
      size_t from = static_cast<size_t>(i) * width;
      r = Constant{base->base, Values(base->v.begin() + static_cast<long>(from),
                                      base->v.begin() + static_cast<long>(from + width))};
      break;
    }
    default:
      break;
  }
  if (!r || r->v.size() != static_cast<size_t>(e.type.components())) return std::nullopt;
  if (r->base != e.type.base) return as_base(*r, e.type.base);
  return r;
}

}  // namespace sc::lint
