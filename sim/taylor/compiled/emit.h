// A tape written as the C++ of a compiled kernel (kernel.h): for every
// node in tape order, its row of the operations' table (ops.h), the forms
// written out with the node's rows, constant and reciprocal in place of
// the table's names. Nothing is derived by hand and nothing here knows what
// the tape models: a generator records its tapes and hands them over with
// an opaque shape id and a comment (sim/propagators/compiled/gen_kernels.cc
// for the flight's).
#pragma once

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/taylor/compiled/kernel.h"
#include "sim/taylor/ops.h"
#include "sim/taylor/tape.h"

namespace marsim::taylor::compiled {

namespace emit_detail {

inline std::string row(int n) { return "c[" + std::to_string(n) + "]"; }

// The form's text with each identifier that is a key of `names` replaced
// by its value.
inline std::string substitute(const char* form, const std::map<std::string, std::string>& names) {
  std::string out;
  for (const char* p = form; *p;) {
    if (std::isalpha(static_cast<unsigned char>(*p)) || *p == '_') {
      const char* q = p;
      while (std::isalnum(static_cast<unsigned char>(*q)) || *q == '_') ++q;
      const std::string id(p, q);
      const auto it = names.find(id);
      out += it == names.end() ? id : it->second;
      p = q;
    } else {
      out += *p++;
    }
  }
  return out;
}

// Whether the form reads identifier `id`.
inline bool reads(const char* form, const char* id) {
  return substitute(form, {{id, "\x01"}}).find('\x01') != std::string::npos;
}

// A leaf's order-0 rows written into o0 (a variable's are the caller's).
inline void emit_leaf(const Node<double>& nd, const std::string& W, const std::string& kc, std::ostream& o0) {
  switch (nd.op) {
    case Op::kTime: o0 << "  " << W << "[0] = t0;\n  " << W << "[1] = 1.0;\n"; break;
    case Op::kConst: o0 << "  " << W << "[0] = " << kc << ";\n"; break;
    case Op::kParam: o0 << "  " << W << "[0] = prm[" << nd.a << "];\n"; break;
    default: break;
  }
}

}  // namespace emit_detail

// The bodies of a kernel's sweeps, and how many reciprocals it keeps.
struct Emitted {
  std::string order0;  // body of sweep0
  std::string orderk;  // body of sweepk<K>
  int num_inv = 0;
};

// The code of one tape, node by node in tape order: the exact forms
// (series.h's arithmetic, bit for bit the interpreter) or the fast ones,
// whose reciprocals inv[0], inv[1], ... sweep0 computes, each before the
// node's order 0 unless it reads it (then right after).
inline Emitted emit(const Tape<double>& tape, bool exact) {
  using emit_detail::row;
  using emit_detail::substitute;
  std::ostringstream o0, ok;
  int num_inv = 0;
  const int nv = tape.num_vars();
  // State coefficients of order K from the derivatives' order K - 1.
  for (int v = 0; v < nv; ++v)
    ok << "  " << row(v) << "[K] = " << row(tape.deriv(v)) << "[K - 1]"
       << (exact ? " / double(K);\n" : " * (1.0 / K);\n");
  for (int i = nv; i < tape.size(); ++i) {
    const auto& nd = tape.nodes()[i];
    const OpInfo& op = op_info(nd.op);
    const std::string W = row(i), kc = "kc[" + std::to_string(i) + "]";
    if (is_leaf(nd.op)) {
      emit_detail::emit_leaf(nd, W, kc, o0);
      continue;
    }
    const std::map<std::string, std::string> names{
        {"W", W}, {"F", nd.a >= 0 ? row(nd.a) : ""}, {"G", nd.b >= 0 ? row(nd.b) : ""}, {"C", kc},
        {"K", "K"}, {"R", "inv[" + std::to_string(num_inv) + "]"}, {"fn", "std"}};
    const bool recip = !exact && std::strcmp(op.reciprocal, "none") != 0;
    const bool after = recip && emit_detail::reads(op.reciprocal, "W");
    const std::string inv_line = "  " + names.at("R") + " = 1.0 / (" + substitute(op.reciprocal, names) + ");\n";
    if (recip && !after) o0 << inv_line;
    o0 << "  " << W << "[0] = " << substitute(op.order0, names) << ";\n";
    if (recip && after) o0 << inv_line;
    num_inv += recip;
    if (!tape.constant_series(i)) ok << "  " << W << "[K] = " << substitute(exact ? op.exact : op.fast, names) << ";\n";
  }
  return {o0.str(), ok.str(), num_inv};
}

// A kernel to write: its tape, its signature (signature.h), the id of the
// shape its generator recorded it for (Kernel::shape) and a line saying
// what that shape is.
struct KernelSource {
  std::uint64_t signature;
  std::uint64_t shape;
  std::string comment;
  const Tape<double>* tape;
};

// Writes path only when its text changes, so regenerating does not
// recompile what did not change.
inline void write_if_changed(const std::string& path, const std::string& text) {
  {
    std::ifstream in(path);
    std::stringstream old;
    old << in.rdbuf();
    if (in && old.str() == text) return;
  }
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write the kernel file " + path);
}

// The types a kernel file's code is written over: the scalar kernels
// (kernel.h), or, with kLaneForm, the same forms over lanes
// (lane_kernel.h: orders K >= 1 only, K up to max_order, each lane's order
// 0 left to its scalar kernel).
struct KernelForm {
  const char* recurrences = "sim/taylor/compiled/recurrences.h";
  const char* table_header = "sim/taylor/compiled/kernel.h";
  const char* prologue = "";  // after the namespace opens
  const char* rows = "Rows";
  const char* number = "double";
  const char* kernel = "Kernel";
  bool order0 = true;
  int max_order = kMaxOrder;
};
inline const KernelForm kScalarForm{};
inline const KernelForm kLaneForm{"sim/taylor/compiled/lane_recurrences.h", "sim/taylor/compiled/lane_kernel.h",
                                  "", "LaneRows", "Lane",
                                  "LaneKernel", false, kMaxOrder};

// Kernel number g: its sweeps in namespace g<g> and its Kernel entry.
inline void write_kernel(std::ostream& out, size_t g, const KernelSource& src, const Emitted& e,
                         const KernelForm& form = kScalarForm) {
  const std::string ns = "g" + std::to_string(g), num = form.number;
  out << "// Kernel " << g << ": " << src.comment << "; " << src.tape->size() << " nodes\n";
  out << "namespace " << ns << " {\n";
  if (form.order0)
    out << "void sweep0(Rows c, [[maybe_unused]] const double* kc, [[maybe_unused]] const double* prm,\n"
           "            [[maybe_unused]] double* inv, [[maybe_unused]] double t0) {\n"
        << e.order0 << "}\n";
  out << "template <int K>\nvoid sweepk(" << form.rows << " c, [[maybe_unused]] const " << num << "* kc,\n"
      << "            [[maybe_unused]] const " << num << "* inv) {\n"
      << e.orderk << "}\n}  // namespace " << ns << "\n";
  out << "extern const " << form.kernel << " kKernel" << g << ";\n";
  out << "const " << form.kernel << " kKernel" << g << " = {" << src.signature << "ull, " << src.tape->size()
      << ", " << src.tape->num_params() << ", " << e.num_inv << ", " << src.shape << "ull,\n    "
      << (form.order0 ? "&" + ns + "::sweep0" : std::string("nullptr")) << ", {nullptr";
  for (int k = 1; k <= kMaxOrder; ++k)
    out << ", " << (k <= form.max_order ? "&" + ns + "::sweepk<" + std::to_string(k) + ">" : std::string("nullptr"));
  out << "}};\n\n";
}

// Writes the kernels spread over num_files files (so a parallel build
// compiles them side by side), dir/kernels_0.cc ..., and their table,
// dir/kernels.cc, in namespace `ns` (e.g. "marsim::taylor::compiled",
// "marsim::taylor::compiled::exact"). `by`: the generator, for the files'
// first line.
inline void write_kernels(const std::vector<KernelSource>& srcs, const std::string& dir, int num_files,
                          bool exact, const std::string& ns, const std::string& by,
                          const KernelForm& form = kScalarForm) {
  const std::string kt = form.kernel;
  std::vector<std::ostringstream> files(num_files);
  for (int f = 0; f < num_files; ++f)
    files[f] << "// Generated by " << by << ": do not edit.\n"
             << "#include <cmath>\n\n#include \"" << form.recurrences << "\"\n\n"
             << "namespace " << ns << " {\nnamespace d = marsim::taylor::detail;\n" << form.prologue << "\n";
  std::ostringstream table, list;
  table << "// Generated by " << by << ": do not edit.\n"
        << "#include \"" << form.table_header << "\"\n\nnamespace " << ns << " {\n\n";
  for (size_t g = 0; g < srcs.size(); ++g) {
    write_kernel(files[g % num_files], g, srcs[g], emit(*srcs[g].tape, exact), form);
    table << "extern const " << kt << " kKernel" << g << ";\n";
    list << "    &kKernel" << g << ",\n";
  }
  table << "\nnamespace {\nconst " << kt << "* const kAll[] = {\n" << list.str() << "};\n}  // namespace\n\n"
        << "int num_kernels() { return " << srcs.size() << "; }\n"
        << "const " << kt << "& kernel(int i) { return *kAll[i]; }\n\n"
        << "}  // namespace " << ns << "\n";
  for (int f = 0; f < num_files; ++f) {
    files[f] << "}  // namespace " << ns << "\n";
    write_if_changed(dir + "/kernels_" + std::to_string(f) + ".cc", files[f].str());
  }
  write_if_changed(dir + "/kernels.cc", table.str());
}

}  // namespace marsim::taylor::compiled
