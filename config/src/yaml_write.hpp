#pragma once
// The YAML emitter: an archive over the same visit() functions as the
// reader, so every key it reads is written, in schema order. Numbers are
// written in their shortest exact form, so reading the file back gives the
// same doubles. Sections and list items marked `.flow` go on one line.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dcabot/common/files.hpp"
#include "dcabot/common/schema_validate.hpp"
#include "dcabot/config/spec.hpp"

namespace dcabot::config::detail {

class Writer : public schema::ArchiveBase<Writer> {
 public:
  /// `omit`: key paths to leave out (see schema::reset_for_replay); may be null.
  Writer(YAML::Emitter& out, const std::vector<std::string>* omit, std::string path)
      : out_(out), omit_(omit), path_(std::move(path)) {}

  template <class T>
  void operator()(T& v, const char* key, const schema::Field& f) {
    if constexpr (schema::OptionalSection<T>) {
      if (!v) return;
    }
    if (omitted(key)) return;
    out_ << YAML::Key << key << YAML::Value;
    write(v, key, f);
  }

  template <class E, std::size_t N>
  void choice(E& v, const char* key, const schema::Choice<E> (&names)[N], const schema::Field&) {
    if (omitted(key)) return;
    for (const auto& c : names)
      if (c.value == v) out_ << YAML::Key << key << YAML::Value << c.name;
  }

  template <class F>
  void group(const char* key, const schema::Field&, F&& fields) {
    if (omitted(key)) return;
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    Writer inner(out_, omit_, schema::join(path_, key));
    fields(inner);
    out_ << YAML::EndMap;
  }

 private:
  bool omitted(const char* key) const {
    return omit_ &&
           std::find(omit_->begin(), omit_->end(), schema::join(path_, key)) != omit_->end();
  }

  template <class S>
  void section(S& s, const char* key, bool flow) {
    section_at(s, schema::join(path_, key), flow);
  }

  /// A section whose key path is `path` (a list item's: `key[i]`, as the omitted keys name it).
  template <class S>
  void section_at(S& s, std::string path, bool flow) {
    if (flow) out_ << YAML::Flow;
    out_ << YAML::BeginMap;
    Writer inner(out_, omit_, std::move(path));
    visit(inner, s);
    out_ << YAML::EndMap;
  }

  template <class T>
  void write(T& v, const char* key, const schema::Field& f) {
    if constexpr (schema::Section<T>) {
      if constexpr (requires { before_writing(v); }) {
        auto written = before_writing(v);
        section(written, key, f.flow);
      } else {
        section(v, key, f.flow);
      }
    } else if constexpr (schema::OptionalSection<T>) {
      write(*v, key, f);
    } else if constexpr (schema::SectionList<T>) {
      if (f.tuple) out_ << YAML::Flow;
      out_ << YAML::BeginSeq;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (f.tuple) {
          out_ << YAML::Flow << YAML::BeginSeq;
          Values values{*this};
          visit(values, v[i]);
          out_ << YAML::EndSeq;
        } else {
          section_at(v[i], schema::detail::indexed(schema::join(path_, key), i), f.flow);
        }
      }
      out_ << YAML::EndSeq;
    } else if constexpr (schema::detail::is_vector<T>::value ||
                         schema::detail::is_array<T>::value) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (const auto& item : v) scalar(item);
      out_ << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, Rgb>) {
      out_ << YAML::Flow << YAML::BeginSeq;
      // 0..1 inside, 0..255 in the file; rounded so 255 * (x / 255) reads back as x.
      for (double c : {v.r, v.g, v.b}) out_ << format_double(std::round(c * 255.0 * 1e6) / 1e6);
      out_ << YAML::EndSeq;
    } else {
      scalar(v);
    }
  }

  template <class T>
  void scalar(const T& v) {
    if constexpr (std::is_same_v<T, double>)
      out_ << format_double(v);
    else
      out_ << v;
  }

  /// The fields of a `.tuple` item as a flow list of their values.
  struct Values : schema::ArchiveBase<Values> {
    explicit Values(Writer& w) : writer(w) {}
    Writer& writer;
    template <class T>
    void operator()(T& v, const char* key, const schema::Field& f) {
      writer.write(v, key, f);
    }
    template <class E, std::size_t N>
    void choice(E& v, const char*, const schema::Choice<E> (&names)[N], const schema::Field&) {
      for (const auto& c : names)
        if (c.value == v) writer.out_ << c.name;
    }
  };

  YAML::Emitter& out_;
  const std::vector<std::string>* omit_;
  std::string path_;
};

}  // namespace dcabot::config::detail
