// Writing the tire data file (docs/data-file.md): readable YAML, one key per line, SI numbers in
// shortest round-trip form with the unit in a trailing comment, so that load(format(x)) == x
// exactly and format(load(format(x))) == format(x) byte for byte.
#include <cstdio>
#include <string>

#include "ftire/atomic_file.h"
#include "ftire/tire_data.h"
#include "ftire/units.h"

namespace ftire {

namespace {

// a YAML double-quoted scalar: exact for any text (line breaks and control characters escaped)
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\x%02x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string list(const std::vector<double>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + format_number(v[i]);
  return out + "]";
}

// Builds the text line by line. `lead` is what stands before a key: indentation, and "- " for
// the first key of a sequence item.
class Emitter {
 public:
  void comment(const std::string& text) { out_ += "# " + text + "\n"; }
  void open(const std::string& lead, const std::string& key) { out_ += lead + key + ":\n"; }
  void number(const std::string& lead, const std::string& key, double v, Dimension d) {
    out_ += lead + key + ": " + format_number(v) + "  # " + si_unit(d) + "\n";
  }
  void numbers(const std::string& lead, const std::string& key, const std::vector<double>& v,
               Dimension d) {
    out_ += lead + key + ": " + list(v) + "  # " + si_unit(d) + "\n";
  }
  void integer(const std::string& lead, const std::string& key, long v) {
    out_ += lead + key + ": " + std::to_string(v) + "\n";
  }
  void text(const std::string& lead, const std::string& key, const std::string& v) {
    out_ += lead + key + ": " + quote(v) + "\n";
  }
  void word(const std::string& lead, const std::string& key, const std::string& v) {
    out_ += lead + key + ": " + v + "\n";
  }
  void raw(const std::string& s) { out_ += s; }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::string pad(int n) { return std::string(static_cast<std::size_t>(n), ' '); }

void emit_curve(Emitter& e, int indent, const ForceDeflection& c) {
  e.numbers(pad(indent), "deflection", c.deflection, Dimension::kLength);
  e.numbers(pad(indent), "fz", c.fz, Dimension::kForce);
}

void emit_cleat(Emitter& e, int indent, const Cleat& c) {
  e.open(pad(indent), "cleat");
  const std::string in = pad(indent + 2);
  e.number(in, "width", c.width, Dimension::kLength);
  e.number(in, "height", c.height, Dimension::kLength);
  e.word(in, "profile", to_string(c.profile));
  e.number(in, "edge", c.edge, Dimension::kLength);
}

void emit_static(Emitter& e, const StaticDataSet& s) {
  e.number("  - ", "pressure", s.pressure, Dimension::kPressure);
  const std::string in = pad(4);
  if (s.flat) {
    e.open(in, "flat");
    emit_curve(e, 6, *s.flat);
  }
  if (s.cleat_transversal) {
    e.open(in, "cleat_transversal");
    emit_cleat(e, 6, s.cleat_transversal->cleat);
    emit_curve(e, 6, s.cleat_transversal->curve);
  }
  if (s.cleat_longitudinal) {
    e.open(in, "cleat_longitudinal");
    emit_cleat(e, 6, s.cleat_longitudinal->cleat);
    emit_curve(e, 6, s.cleat_longitudinal->curve);
  }
  if (s.camber_flat) {
    e.open(in, "camber_flat");
    e.number(pad(6), "camber", s.camber_flat->camber, Dimension::kAngle);
    emit_curve(e, 6, s.camber_flat->curve);
  }
  if (s.camber_cleat) {
    e.open(in, "camber_cleat");
    e.number(pad(6), "camber", s.camber_cleat->camber, Dimension::kAngle);
    emit_cleat(e, 6, s.camber_cleat->cleat);
    emit_curve(e, 6, s.camber_cleat->curve);
  }
  if (!s.rolling.empty()) {
    e.open(in, "rolling");
    for (const RollingCase& r : s.rolling) {
      e.number(pad(6) + "- ", "speed", r.speed, Dimension::kSpeed);
      emit_curve(e, 8, r.curve);
    }
  }
  if (s.lateral_stiffness)
    e.number(in, "lateral_stiffness", *s.lateral_stiffness, Dimension::kStiffness);
  if (s.longitudinal_stiffness)
    e.number(in, "longitudinal_stiffness", *s.longitudinal_stiffness, Dimension::kStiffness);
  if (s.torsional_stiffness)
    e.number(in, "torsional_stiffness", *s.torsional_stiffness,
             Dimension::kRotationalStiffness);
  if (s.footprint) {
    e.open(in, "footprint");
    e.number(pad(6), "length", s.footprint->length, Dimension::kLength);
    e.number(pad(6), "width", s.footprint->width, Dimension::kLength);
  }
}

}  // namespace

std::string format_basic_data(const TireData& t) {
  Emitter e;
  const std::string in = pad(2);
  e.comment("FTire tire data file, schema version 1 (docs/data-file.md).");
  e.comment("Basic data. Numbers are SI (m, kg, s, N, Pa gauge, rad, K), the unit in each comment.");
  e.comment("Preprocessed internal data, if any, follows as a second document after a line ---.");
  e.integer("", "schema_version", kTireDataSchemaVersion);

  e.open("", "identification");
  e.text(in, "size", t.identification.size);
  if (t.identification.name) e.text(in, "name", *t.identification.name);
  if (t.identification.manufacturer) e.text(in, "manufacturer", *t.identification.manufacturer);

  const Geometry& g = t.geometry;
  e.open("", "geometry");
  e.number(in, "rolling_circumference", g.rolling_circumference, Dimension::kLength);
  e.number(in, "overall_diameter", g.overall_diameter, Dimension::kLength);
  e.number(in, "section_width", g.section_width, Dimension::kLength);
  e.number(in, "rim_diameter", g.rim_diameter, Dimension::kLength);
  e.number(in, "rim_width", g.rim_width, Dimension::kLength);
  e.number(in, "tread_width", g.tread_width, Dimension::kLength);
  if (const auto* depth = std::get_if<double>(&g.tread_depth)) {
    e.number(in, "tread_depth", *depth, Dimension::kLength);
  } else {
    const auto& p = std::get<TreadDepthProfile>(g.tread_depth);
    e.open(in, "tread_depth");
    e.numbers(pad(4), "y", p.y, Dimension::kLength);
    e.numbers(pad(4), "depth", p.depth, Dimension::kLength);
  }
  e.number(in, "cap_base_height", g.cap_base_height, Dimension::kLength);
  if (g.belt_profile) {
    e.open(in, "belt_profile");
    e.numbers(pad(4), "y", g.belt_profile->y, Dimension::kLength);
    e.numbers(pad(4), "drop", g.belt_profile->drop, Dimension::kLength);
  }

  e.open("", "mass");
  e.number(in, "total", t.mass.total, Dimension::kMass);
  e.number(in, "belt_fraction", t.mass.belt_fraction, Dimension::kDimensionless);

  e.open("", "tread");
  e.number(in, "rubber_modulus", t.tread.rubber_modulus, Dimension::kPressure);
  e.number(in, "net_to_gross", t.tread.net_to_gross, Dimension::kDimensionless);
  e.number(in, "rubber_loss_factor", t.tread.rubber_loss_factor, Dimension::kDimensionless);
  // written only where it is used, so files of the linear column keep their bytes (and hash)
  if (t.tread.compression_progression != 0.0)
    e.number(in, "compression_progression", t.tread.compression_progression,
             Dimension::kDimensionless);

  e.open("", "friction");
  if (const auto* mu = std::get_if<double>(&t.friction.adhesion)) {
    e.number(in, "adhesion", *mu, Dimension::kDimensionless);
  } else {
    const auto& a = std::get<AdhesionTable>(t.friction.adhesion);
    e.open(in, "adhesion");
    e.numbers(pad(4), "contact_pressure", a.contact_pressure, Dimension::kPressure);
    e.numbers(pad(4), "mu", a.mu, Dimension::kDimensionless);
  }
  e.open(in, "sliding");
  e.numbers(pad(4), "sliding_speed", t.friction.sliding.sliding_speed, Dimension::kSpeed);
  e.numbers(pad(4), "mu", t.friction.sliding.mu, Dimension::kDimensionless);

  if (!t.modal.empty()) {
    e.open("", "modal");
    for (const ModalDataSet& set : t.modal) {
      e.number("  - ", "pressure", set.pressure, Dimension::kPressure);
      e.open(pad(4), "modes");
      for (const Mode& m : set.modes) {
        e.open(pad(6), m.name);
        e.number(pad(8), "frequency", m.frequency, Dimension::kFrequency);
        e.number(pad(8), "damping_ratio", m.damping_ratio, Dimension::kDimensionless);
      }
    }
  }

  if (!t.static_data.empty()) {
    e.open("", "static");
    for (const StaticDataSet& s : t.static_data) emit_static(e, s);
  }

  e.open("", "operating");
  e.number(in, "nominal_pressure", t.operating.nominal_pressure, Dimension::kPressure);
  e.number(in, "nominal_load", t.operating.nominal_load, Dimension::kForce);
  e.number(in, "ambient_temperature", t.operating.ambient_temperature, Dimension::kTemperature);

  const Discretization& z = t.discretization;
  e.open("", "discretization");
  e.integer(in, "belt_segments", z.belt_segments);
  e.integer(in, "contact_lines", z.contact_lines);
  e.number(in, "contact_spacing", z.contact_spacing, Dimension::kLength);
  e.word(in, "contact_placement",
         z.contact_placement == ContactPlacement::kParallel ? "parallel" : "random");
  e.integer(in, "random_seed", z.random_seed);
  e.number(in, "max_rim_rotation_per_step", z.max_rim_rotation_per_step, Dimension::kAngle);
  // written only where used, so that files without it keep their bytes and hash
  if (z.contact_subpoints != 1) e.integer(in, "contact_subpoints", z.contact_subpoints);

  const Provenance& p = t.provenance;
  if (!p.empty()) {
    e.open("", "provenance");
    if (p.tool) e.text(in, "tool", *p.tool);
    if (p.version) e.text(in, "version", *p.version);
    if (p.date) e.text(in, "date", *p.date);
    if (!p.inputs.empty()) {
      e.open(in, "inputs");
      for (const ProvenanceInput& i : p.inputs) {
        e.text(pad(4) + "- ", "path", i.path);
        e.text(pad(6), "sha256", i.sha256);
      }
    }
    if (!p.assumed.empty()) {
      std::string items;
      for (const std::string& a : p.assumed) items += (items.empty() ? "" : ", ") + quote(a);
      e.raw(in + "assumed: [" + items + "]\n");
    }
    if (p.notes) e.text(in, "notes", *p.notes);
  }
  return e.take();
}

std::string format_preprocessed(const PreprocessedData& d) {
  Emitter e;
  e.raw("---\n");
  e.comment("Preprocessed internal data, written by preprocessing: current while");
  e.comment("basic_data_sha256 is the SHA-256 of the first document's bytes and the preprocessing");
  e.comment("version matches. Values are SI; their meaning is documented by the model.");
  e.open("", "preprocessed");
  e.text("  ", "basic_data_sha256", d.basic_data_sha256);
  e.text("  ", "preprocessing_version", d.preprocessing_version);
  e.word("  ", "hand_parameterized", d.hand_parameterized ? "true" : "false");
  if (d.internal.empty()) {
    e.raw("  internal: {}\n");
  } else {
    e.open("  ", "internal");
    for (const InternalValue& v : d.internal)
      e.raw("    " + v.name + ": " +
            (v.values.size() == 1 ? format_number(v.values[0]) : list(v.values)) + "\n");
  }
  return e.take();
}

void write_tire_data_file(const std::string& path, const TireData& data,
                          const std::optional<PreprocessedData>& internal_for_this_basic_data,
                          const std::vector<std::string>& inputs) {
  check_tire_data(data);
  std::string text = format_basic_data(data);
  if (internal_for_this_basic_data) {
    PreprocessedData d = *internal_for_this_basic_data;
    d.basic_data_sha256 = tire_data_hash(text);
    check_preprocessed(d);
    text += format_preprocessed(d);
  }
  write_text_atomic(path, text, inputs);
}

std::string append_preprocessed(const std::string& original_file_text, PreprocessedData data) {
  const TireDataDocuments docs = split_tire_data_documents(original_file_text, "<text>");
  data.basic_data_sha256 = tire_data_hash(original_file_text);
  check_preprocessed(data);
  std::string text = original_file_text.substr(0, docs.first_end);
  if (!text.empty() && text.back() != '\n') text += '\n';
  return text + format_preprocessed(data);
}

}  // namespace ftire
