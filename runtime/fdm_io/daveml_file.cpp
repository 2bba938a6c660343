#include "runtime/fdm_io/daveml_file.h"

#include <expat.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/fdm_io/vehicle_file.h"

namespace fvss::fdm_io {
namespace {

using namespace fvss::fdm::daveml;

// The document as a small tree: local element names (namespace prefixes dropped), attributes,
// the text directly inside, the children and the line each element starts on.
struct Node {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;
  std::vector<Node> children;
  int line = 0;

  const std::string* attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
  const Node* child(std::string_view n) const {
    for (const Node& c : children)
      if (c.name == n) return &c;
    return nullptr;
  }
};

constexpr int kMaxDepth = 200;  // far beyond any model; a deeper file is hostile or broken

std::string local_name(const char* n) {
  std::string_view s(n);
  const auto colon = s.rfind(':');
  const auto sep = s.rfind('|');  // expat's namespace separator, if namespaces were on
  const auto cut = std::max(colon == std::string_view::npos ? 0 : colon + 1, sep == std::string_view::npos ? 0 : sep + 1);
  return std::string(s.substr(cut));
}

struct Builder {
  XML_Parser parser = nullptr;
  std::vector<Node*> open;
  Node root;
  bool has_root = false;
  std::string error;

  static void start(void* self, const char* name, const char** attributes) {
    auto* b = static_cast<Builder*>(self);
    if (!b->error.empty()) return;
    if (static_cast<int>(b->open.size()) >= kMaxDepth) {
      b->error = "elements nest deeper than 200 levels";
      XML_StopParser(b->parser, XML_FALSE);
      return;
    }
    Node n;
    n.name = local_name(name);
    n.line = static_cast<int>(XML_GetCurrentLineNumber(b->parser));
    for (int i = 0; attributes[i]; i += 2) n.attributes.emplace_back(local_name(attributes[i]), attributes[i + 1]);
    if (b->open.empty()) {
      if (b->has_root) return;
      b->root = std::move(n);
      b->has_root = true;
      b->open.push_back(&b->root);
    } else {
      b->open.back()->children.push_back(std::move(n));
      b->open.push_back(&b->open.back()->children.back());
    }
  }
  static void end(void* self, const char*) {
    auto* b = static_cast<Builder*>(self);
    if (!b->open.empty()) b->open.pop_back();
  }
  static void text(void* self, const char* s, int len) {
    auto* b = static_cast<Builder*>(self);
    if (!b->open.empty()) b->open.back()->text.append(s, static_cast<std::size_t>(len));
  }
};

Result<Node> parse_xml(const std::string& xml, const std::string& file) {
  Builder b;
  std::unique_ptr<std::remove_pointer_t<XML_Parser>, decltype(&XML_ParserFree)> parser(XML_ParserCreate(nullptr),
                                                                                        &XML_ParserFree);
  if (!parser) return Error{file + ": out of memory for the XML parser"};
  b.parser = parser.get();
  XML_SetUserData(b.parser, &b);
  XML_SetElementHandler(b.parser, &Builder::start, &Builder::end);
  XML_SetCharacterDataHandler(b.parser, &Builder::text);
  // Never read a DTD or an external entity: a model file is self-contained.
  XML_SetParamEntityParsing(b.parser, XML_PARAM_ENTITY_PARSING_NEVER);
  if (XML_Parse(b.parser, xml.data(), static_cast<int>(xml.size()), XML_TRUE) == XML_STATUS_ERROR || !b.error.empty()) {
    const int line = static_cast<int>(XML_GetCurrentLineNumber(b.parser));
    const std::string why = b.error.empty() ? XML_ErrorString(XML_GetErrorCode(b.parser)) : b.error;
    return Error{file + ":" + std::to_string(line) + ": not well-formed XML: " + why};
  }
  if (!b.has_root) return Error{file + ": no XML element in the file"};
  return std::move(b.root);
}

// Elements that document and never compute: skipped wherever they appear.
const std::set<std::string, std::less<>> kDocumentation{
    "description", "provenance", "author", "address", "contactInfo", "creationDate", "fileVersion", "documentRef",
    "modificationRef", "modificationRecord", "extraDocRef", "reference", "isStdAIAA", "uncertainty", "confidenceBound",
    "internalValues", "signalID"};

// What a variableDef may say (DAVE-ML 2.0); anything else could change its value unseen.
const std::set<std::string, std::less<>> kVariableAttributes{"name",     "varID",    "units",  "axisSystem", "sign",
                                                              "alias",    "symbol",   "initialValue", "minValue",
                                                              "maxValue", "xmlns"};

class Translator {
 public:
  explicit Translator(std::string file) { out_.file = std::move(file); }

  Result<ModelSource> run(const Node& root) {
    if (root.name != "DAVEfunc")
      return Error{out_.file + ":" + std::to_string(root.line) + ": not a DAVE-ML model: the root element is <" +
                   root.name + ">, expected <DAVEfunc>"};
    for (const Node& n : root.children) {
      if (n.name == "fileHeader") header(n);
      else if (n.name == "variableDef") variable(n);
      else if (n.name == "breakpointDef") breakpoint(n);
      else if (n.name == "griddedTableDef") gridded(n);
      else if (n.name == "ungriddedTableDef") ungridded(n);
      else if (n.name == "function") function(n);
      else if (n.name == "checkData") checks(n);
      else unsupported(n, "DAVE-ML element");
      if (error_) return Error{*error_};
    }
    return std::move(out_);
  }

 private:
  void fail(const Node& n, const std::string& what) {
    if (!error_) error_ = out_.file + ":" + std::to_string(n.line) + ": " + what;
  }
  void unsupported(const Node& n, const char* kind) {
    if (kDocumentation.count(n.name)) return;
    fail(n, std::string("unsupported ") + kind + " <" + n.name + ">");
  }
  std::string required(const Node& n, const char* key) {
    const std::string* v = n.attribute(key);
    if (!v || v->empty()) {
      fail(n, "<" + n.name + "> needs the attribute " + key);
      return {};
    }
    return *v;
  }
  std::optional<double> number_attribute(const Node& n, const char* key) {
    const std::string* v = n.attribute(key);
    if (!v) return std::nullopt;
    const auto d = to_number(*v);
    if (!d) fail(n, std::string("attribute ") + key + "=\"" + *v + "\" is not a number");
    return d;
  }
  static std::optional<double> to_number(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    if (s.empty()) return std::nullopt;
    const std::string copy(s);
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size() || !std::isfinite(d)) return std::nullopt;
    return d;
  }
  // Numbers separated by commas and/or white space.
  std::vector<double> numbers(const Node& n) {
    std::vector<double> v;
    std::string token;
    auto flush = [&] {
      if (token.empty()) return;
      const double d = to_number(token).value_or(std::nan(""));
      if (std::isnan(d)) fail(n, "'" + token.substr(0, 40) + "' in <" + n.name + "> is not a number");
      else v.push_back(d);
      token.clear();
    };
    for (char c : n.text) {
      if (c == ',' || std::isspace(static_cast<unsigned char>(c))) flush();
      else token += c;
    }
    flush();
    for (const Node& c : n.children) unsupported(c, "element");
    return v;
  }
  static std::string trimmed(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return {};
    const auto b = s.find_last_not_of(" \t\r\n");
    return s.substr(a, b - a + 1);
  }

  void header(const Node& n) {
    if (const std::string* name = n.attribute("name")) out_.title = *name;
  }

  void variable(const Node& n) {
    VariableDef v;
    v.line = n.line;
    v.id = required(n, "varID");
    v.name = n.attribute("name") ? *n.attribute("name") : v.id;
    v.units = n.attribute("units") ? *n.attribute("units") : "";
    v.initial = number_attribute(n, "initialValue");
    v.min = number_attribute(n, "minValue");
    v.max = number_attribute(n, "maxValue");
    for (const auto& [key, value] : n.attributes)
      if (!kVariableAttributes.count(key)) fail(n, "unsupported attribute " + key + "=\"" + value + "\" of <variableDef>");
    for (const Node& c : n.children) {
      if (c.name == "calculation") {
        const Node* math = c.child("math");
        if (!math) { fail(c, "<calculation> without <math>"); break; }
        const Node* e = only_expression(*math);
        if (e) v.calculation = expression(*e);
      } else if (c.name == "isInput") {
        v.is_input = true;
      } else if (c.name == "isOutput") {
        v.is_output = true;
      } else if (c.name == "isState" || c.name == "isStateDeriv") {
        fail(c, "<" + c.name + "> (a model with integrated states) is not supported: states belong to the flight model");
      } else {
        unsupported(c, "element in <variableDef>");
      }
    }
    out_.variables.push_back(std::move(v));
  }

  const Node* only_expression(const Node& parent) {
    const Node* found = nullptr;
    for (const Node& c : parent.children) {
      if (kDocumentation.count(c.name)) continue;
      if (found) { fail(c, "<" + parent.name + "> holds more than one expression"); return nullptr; }
      found = &c;
    }
    if (!found) fail(parent, "<" + parent.name + "> holds no expression");
    return found;
  }

  std::optional<Op> operator_of(const Node& n) {
    static const std::vector<std::pair<std::string_view, Op>> kOps{
        {"plus", Op::kPlus}, {"minus", Op::kMinus}, {"times", Op::kTimes}, {"divide", Op::kDivide},
        {"power", Op::kPower}, {"abs", Op::kAbs}, {"root", Op::kSqrt}, {"exp", Op::kExp}, {"ln", Op::kLn},
        {"log", Op::kLog}, {"floor", Op::kFloor}, {"ceiling", Op::kCeiling}, {"sin", Op::kSin}, {"cos", Op::kCos},
        {"tan", Op::kTan}, {"arcsin", Op::kArcsin}, {"arccos", Op::kArccos}, {"arctan", Op::kArctan},
        {"min", Op::kMin}, {"max", Op::kMax}, {"quotient", Op::kQuotient}, {"rem", Op::kRem}, {"lt", Op::kLt},
        {"gt", Op::kGt}, {"leq", Op::kLeq}, {"geq", Op::kGeq}, {"eq", Op::kEq}, {"neq", Op::kNeq},
        {"and", Op::kAnd}, {"or", Op::kOr}, {"not", Op::kNot}, {"xor", Op::kXor}};
    if (n.name == "csymbol") {
      // DAVE-ML's function space (daveml.org/function_spaces.html): atan2(y, x), first operand y.
      const std::string* url = n.attribute("definitionURL");
      const std::string text = trimmed(n.text);
      if ((url && url->size() >= 6 && url->substr(url->size() - 6) == "#atan2") || text == "atan2") return Op::kAtan2;
      fail(n, "unsupported <csymbol> '" + (url ? *url : text) + "' (only DAVE-ML's atan2 is known)");
      return std::nullopt;
    }
    for (const auto& [name, op] : kOps)
      if (n.name == name) {
        if (!n.children.empty()) fail(n.children.front(), "unsupported qualifier <" + n.children.front().name + "> of <" + n.name + ">");
        return op;
      }
    fail(n, "unsupported MathML element <" + n.name + ">");
    return std::nullopt;
  }

  Expr expression(const Node& n, int depth = 0) {
    Expr e;
    e.line = n.line;
    if (error_) return e;
    if (depth > kMaxDepth) { fail(n, "a calculation nests deeper than 200 levels"); return e; }
    if (n.name == "cn") {
      if (const std::string* type = n.attribute("type"); type && *type != "real" && *type != "integer")
        fail(n, "unsupported <cn type=\"" + *type + "\">");
      if (!n.children.empty()) fail(n.children.front(), "unsupported <" + n.children.front().name + "> inside <cn>");
      const auto d = to_number(n.text);
      if (!d) fail(n, "<cn>" + trimmed(n.text).substr(0, 40) + "</cn> is not a number");
      e.number = d.value_or(0);
    } else if (n.name == "ci") {
      e.kind = Expr::Kind::kVariable;
      e.variable = trimmed(n.text);
      if (e.variable.empty()) fail(n, "empty <ci>");
    } else if (n.name == "pi" || n.name == "exponentiale" || n.name == "true" || n.name == "false") {
      e.number = n.name == "pi" ? std::numbers::pi : n.name == "exponentiale" ? std::numbers::e : n.name == "true" ? 1 : 0;
    } else if (n.name == "apply") {
      std::vector<const Node*> parts;
      for (const Node& c : n.children)
        if (!kDocumentation.count(c.name)) parts.push_back(&c);
      if (parts.empty()) { fail(n, "empty <apply>"); return e; }
      // <apply><piecewise>...</piecewise></apply>, as the F-16 files write it: the expression itself.
      if (parts.size() == 1 && (parts[0]->name == "piecewise" || parts[0]->name == "apply")) return expression(*parts[0], depth + 1);
      e.kind = Expr::Kind::kApply;
      if (const auto op = operator_of(*parts[0])) e.op = *op;
      for (std::size_t i = 1; i < parts.size(); ++i) e.args.push_back(expression(*parts[i], depth + 1));
    } else if (n.name == "piecewise") {
      e.kind = Expr::Kind::kPiecewise;
      const Node* otherwise = nullptr;
      for (const Node& c : n.children) {
        if (c.name == "piece") {
          std::vector<const Node*> parts;
          for (const Node& p : c.children)
            if (!kDocumentation.count(p.name)) parts.push_back(&p);
          if (parts.size() != 2) { fail(c, "<piece> needs a value and a condition"); return e; }
          e.args.push_back(expression(*parts[0], depth + 1));
          e.args.push_back(expression(*parts[1], depth + 1));
        } else if (c.name == "otherwise") {
          if (otherwise) fail(c, "<piecewise> with two <otherwise>");
          otherwise = &c;
        } else {
          unsupported(c, "element in <piecewise>");
        }
      }
      if (otherwise) {
        const Node* v = only_expression(*otherwise);
        if (v) e.args.push_back(expression(*v, depth + 1));
        e.has_otherwise = true;
      }
    } else {
      fail(n, "unsupported MathML element <" + n.name + ">");
    }
    return e;
  }

  void breakpoint(const Node& n) {
    BreakpointDef b;
    b.line = n.line;
    b.id = required(n, "bpID");
    for (const Node& c : n.children) {
      if (c.name == "bpVals") b.values = numbers(c);
      else unsupported(c, "element in <breakpointDef>");
    }
    out_.breakpoints.push_back(std::move(b));
  }

  std::string gridded(const Node& n, const std::string& fallback_id = {}) {
    GriddedTable t;
    t.line = n.line;
    t.id = n.attribute("gtID") ? *n.attribute("gtID") : fallback_id;
    if (t.id.empty()) fail(n, "<griddedTableDef> needs the attribute gtID");
    for (const Node& c : n.children) {
      if (c.name == "breakpointRefs") {
        for (const Node& r : c.children) {
          if (r.name == "bpRef") t.breakpoints.push_back(required(r, "bpID"));
          else unsupported(r, "element in <breakpointRefs>");
        }
      } else if (c.name == "dataTable") {
        t.values = numbers(c);
      } else {
        unsupported(c, "element in <griddedTableDef>");
      }
    }
    out_.gridded.push_back(std::move(t));
    return out_.gridded.back().id;
  }

  std::string ungridded(const Node& n, const std::string& fallback_id = {}) {
    UngriddedTable t;
    t.line = n.line;
    t.id = n.attribute("utID") ? *n.attribute("utID") : fallback_id;
    if (t.id.empty()) fail(n, "<ungriddedTableDef> needs the attribute utID");
    for (const Node& c : n.children) {
      if (c.name == "dataPoint") t.points.push_back(numbers(c));
      else unsupported(c, "element in <ungriddedTableDef>");
    }
    out_.ungridded.push_back(std::move(t));
    return out_.ungridded.back().id;
  }

  IndependentVar independent(const Node& n) {
    IndependentVar in;
    in.line = n.line;
    in.variable = required(n, "varID");
    in.min = number_attribute(n, "min");
    in.max = number_attribute(n, "max");
    if (const std::string* x = n.attribute("extrapolate")) {
      if (*x == "neither") in.extrapolate = Extrapolate::kNeither;
      else if (*x == "min") in.extrapolate = Extrapolate::kMin;
      else if (*x == "max") in.extrapolate = Extrapolate::kMax;
      else if (*x == "both") in.extrapolate = Extrapolate::kBoth;
      else fail(n, "unsupported extrapolate=\"" + *x + "\" (neither, min, max or both)");
    }
    if (const std::string* x = n.attribute("interpolate")) {
      if (*x == "linear") in.interpolation = Interpolation::kLinear;
      else if (*x == "floor") in.interpolation = Interpolation::kFloor;
      else if (*x == "ceiling") in.interpolation = Interpolation::kCeiling;
      else if (*x == "discrete") in.interpolation = Interpolation::kDiscrete;
      else if (*x == "quadraticSpline") in.interpolation = Interpolation::kQuadraticSpline;
      else if (*x == "cubicSpline") in.interpolation = Interpolation::kCubicSpline;
      else fail(n, "unsupported interpolate=\"" + *x + "\" (linear, floor, ceiling, discrete, quadraticSpline or cubicSpline)");
    }
    return in;
  }

  void function(const Node& n) {
    FunctionDef f;
    f.line = n.line;
    f.name = n.attribute("name") ? *n.attribute("name") : "(unnamed)";
    const std::string generated = "function@" + std::to_string(n.line);
    std::vector<double> simple_x, simple_y;
    bool simple = false;
    for (const Node& c : n.children) {
      if (c.name == "independentVarRef") {
        f.inputs.push_back(independent(c));
      } else if (c.name == "dependentVarRef") {
        f.output = required(c, "varID");
      } else if (c.name == "independentVarPts") {  // DAVE-ML's simple 1-D form: points inline
        f.inputs.push_back(independent(c));
        simple_x = numbers(c);
        simple = true;
      } else if (c.name == "dependentVarPts") {
        f.output = required(c, "varID");
        simple_y = numbers(c);
      } else if (c.name == "functionDefn") {
        for (const Node& d : c.children) {
          if (d.name == "griddedTableDef") f.table = gridded(d, generated);
          else if (d.name == "griddedTableRef") f.table = required(d, "gtID");
          else if (d.name == "ungriddedTableDef") { f.table = ungridded(d, generated); f.ungridded = true; }
          else if (d.name == "ungriddedTableRef") { f.table = required(d, "utID"); f.ungridded = true; }
          else unsupported(d, "element in <functionDefn>");
        }
      } else {
        unsupported(c, "element in <function>");
      }
    }
    if (simple) {
      if (simple_x.size() != simple_y.size()) fail(n, "independentVarPts and dependentVarPts differ in length");
      BreakpointDef b{generated, simple_x, n.line};
      out_.breakpoints.push_back(b);
      out_.gridded.push_back(GriddedTable{generated, {generated}, simple_y, n.line});
      f.table = generated;
    }
    if (f.output.empty()) fail(n, "<function> '" + f.name + "' has no dependentVarRef");
    if (f.table.empty()) fail(n, "<function> '" + f.name + "' has no table");
    out_.functions.push_back(std::move(f));
  }

  std::vector<CheckSignal> signals(const Node& n, bool outputs) {
    std::vector<CheckSignal> v;
    for (const Node& s : n.children) {
      if (s.name != "signal") { unsupported(s, "element in check data"); continue; }
      CheckSignal c;
      const Node* name = s.child("signalName");
      if (!name) name = s.child("varID");
      const Node* value = s.child("signalValue");
      if (!name || !value) { fail(s, "<signal> needs a signalName and a signalValue"); continue; }
      c.name = trimmed(name->text);
      c.value = to_number(value->text).value_or(std::nan(""));
      if (std::isnan(c.value)) fail(*value, "<signalValue> is not a number");
      if (const Node* tol = s.child("tol"); tol && outputs) c.tolerance = to_number(tol->text).value_or(0);
      v.push_back(std::move(c));
    }
    return v;
  }

  void checks(const Node& n) {
    for (const Node& shot : n.children) {
      if (shot.name != "staticShot") { unsupported(shot, "element in <checkData>"); continue; }
      CheckCase c;
      c.line = shot.line;
      c.name = shot.attribute("name") ? *shot.attribute("name") : "";
      for (const Node& part : shot.children) {
        if (part.name == "checkInputs") c.inputs = signals(part, false);
        else if (part.name == "checkOutputs") c.outputs = signals(part, true);
        else unsupported(part, "element in <staticShot>");
      }
      out_.checks.push_back(std::move(c));
    }
  }

  ModelSource out_;
  std::optional<std::string> error_;
};

}  // namespace

Result<ModelSource> parse_daveml(const std::string& xml_text, const std::string& source_name) {
  auto root = parse_xml(xml_text, source_name);
  if (!root) return root.take_error();
  return Translator(source_name).run(*root);
}

Result<ModelSource> read_daveml_file(const std::filesystem::path& path) {
  auto text = read_text_file(path);
  if (!text) return text.take_error();
  return parse_daveml(*text, path.filename().string());
}

Result<fdm::daveml::Model> load_daveml_model(const std::filesystem::path& path) {
  auto source = read_daveml_file(path);
  if (!source) return source.take_error();
  return fdm::daveml::Model::compile(*source);
}

}  // namespace fvss::fdm_io
