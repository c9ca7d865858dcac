#pragma once
/// One serializer for configuration structs. A struct lists its fields once:
///
///   struct TrialConfig {
///     int trials = 1;
///     double settle = 3.0;
///     template <class V, class S> static void Fields(V& v, S& s) {
///       v("trials", s.trials);
///       v("settle", s.settle, 1.0);  // a record without the field: 1.0 (what it meant then)
///     }
///   };
///
/// and ToRecord / FromRecord write and read it as a JSON object. Fields are bools, integers,
/// doubles (NaN and inf as null), strings, vectors of these, and nested structs with their own
/// Fields. A record missing a field keeps the struct's default (or the third argument: the
/// value the field had before it was recorded); a field of the wrong type throws InputError
/// naming the source and the field. Runs write their whole configuration this way to
/// config.json and read it back on --resume.

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "ksobi/common/error.h"
#include "ksobi/common/json.h"

namespace ksobi {

/// The fields of T: by default its static member Fields(v, s). A struct that cannot carry one
/// (a lower layer's configuration) gets a specialization with the same signature:
///   template <> struct RecordFields<task::KickTaskConfig> {
///     template <class V, class S> static void Visit(V& v, S& s) { v("settle", s.settle); ... }
///   };
template <class T, class = void>
struct RecordFields {
  static constexpr bool kMemberFields = true;  ///< (specializations have none of this)
  template <class V, class S>
  static void Visit(V& v, S& s) {
    T::Fields(v, s);
  }
};

namespace record_detail {

// any visitor: detects a struct's Fields without instantiating its body
struct Probe {
  template <class... A>
  void operator()(A&&...) {}
};
template <class T, class = void>
struct HasMemberFields : std::false_type {};
template <class T>
struct HasMemberFields<T,
                       std::void_t<decltype(T::Fields(std::declval<Probe&>(), std::declval<T&>()))>>
    : std::true_type {};
template <class T, class = void>
struct IsSpecialized : std::true_type {};
template <class T>
struct IsSpecialized<T, std::void_t<decltype(RecordFields<T>::kMemberFields)>> : std::false_type {};
template <class T>
struct HasFields : std::bool_constant<HasMemberFields<T>::value || IsSpecialized<T>::value> {};

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

class Writer {
 public:
  explicit Writer(nlohmann::json* out) : out_(out) {}
  template <class T>
  void operator()(const char* key, const T& value) {
    (*out_)[key] = Value(value);
  }
  template <class T, class U>
  void operator()(const char* key, const T& value, const U&) {
    (*out_)[key] = Value(value);
  }
  template <class T>
  static nlohmann::json Value(const T& v) {
    if constexpr (HasFields<T>::value) {
      nlohmann::json o = nlohmann::json::object();
      Writer w(&o);
      RecordFields<T>::Visit(w, v);
      return o;
    } else if constexpr (IsVector<T>::value) {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : v) a.push_back(Value(e));
      return a;
    } else if constexpr (std::is_floating_point_v<T>) {
      return JsonOrNull(v);
    } else {
      return nlohmann::json(v);
    }
  }

 private:
  nlohmann::json* out_;
};

class Reader {
 public:
  Reader(const nlohmann::json& in, std::string source, std::string ctx)
      : in_(in), source_(std::move(source)), ctx_(std::move(ctx)) {}
  template <class T>
  void operator()(const char* key, T& value) {
    const auto it = in_.find(key);
    if (it != in_.end()) Read(*it, JoinField(ctx_, key), &value);
  }
  template <class T, class U>
  void operator()(const char* key, T& value, const U& if_absent) {
    const auto it = in_.find(key);
    if (it == in_.end())
      value = if_absent;
    else
      Read(*it, JoinField(ctx_, key), &value);
  }
  template <class T>
  void Read(const nlohmann::json& j, const std::string& field, T* v) const {
    auto fail = [&](const char* expected) {
      throw InputError(source_, 0,
                       "field '" + field + "': expected " + expected + ", got " +
                           (j.is_primitive() ? j.dump() : std::string(j.type_name())));
    };
    if constexpr (HasFields<T>::value) {
      if (!j.is_object()) fail("an object");
      Reader r(j, source_, field);
      RecordFields<T>::Visit(r, *v);
    } else if constexpr (IsVector<T>::value) {
      if (!j.is_array()) fail("an array");
      v->clear();
      for (size_t i = 0; i < j.size(); ++i) {
        typename T::value_type e{};
        Read(j[i], field + "[" + std::to_string(i) + "]", &e);
        v->push_back(std::move(e));
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!j.is_boolean()) fail("true or false");
      *v = j.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!j.is_number_integer()) fail("an integer");
      if constexpr (std::is_unsigned_v<T>) {
        if (!j.is_number_unsigned()) fail("an integer of 0 or more");
        *v = j.get<T>();
      } else {
        const int64_t x = j.get<int64_t>();
        if (x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max())
          fail("an integer in range");
        *v = static_cast<T>(x);
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      if (j.is_null()) {
        *v = std::numeric_limits<T>::quiet_NaN();
      } else {
        if (!j.is_number()) fail("a number");
        *v = j.get<T>();
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!j.is_string()) fail("a string");
      *v = j.get<std::string>();
    } else {
      static_assert(sizeof(T) == 0, "a record field of an unsupported type");
    }
  }

 private:
  const nlohmann::json& in_;
  std::string source_, ctx_;
};

// every key of an object that names no field (nested structs checked too), as "a.b"
class UnknownKeys {
 public:
  UnknownKeys(const nlohmann::json& in, std::string ctx, std::vector<std::string>* out)
      : in_(in), ctx_(std::move(ctx)), out_(out) {}
  template <class T>
  void operator()(const char* key, T& value) {
    known_.push_back(key);
    const auto it = in_.find(key);
    if constexpr (HasFields<T>::value) {
      if (it != in_.end() && it->is_object()) {
        UnknownKeys u(*it, JoinField(ctx_, key), out_);
        RecordFields<T>::Visit(u, value);
        u.Finish();
      }
    } else if constexpr (IsVector<T>::value) {
      // an array of structs: each element's keys, as "key[i].field"
      using E = typename T::value_type;
      if constexpr (HasFields<E>::value) {
        if (it != in_.end() && it->is_array()) {
          for (size_t i = 0; i < it->size(); ++i) {
            if (!(*it)[i].is_object()) continue;
            E probe{};
            UnknownKeys u((*it)[i], JoinField(ctx_, key) + "[" + std::to_string(i) + "]", out_);
            RecordFields<E>::Visit(u, probe);
            u.Finish();
          }
        }
      }
    }
  }
  template <class T, class U>
  void operator()(const char* key, T& value, const U&) {
    (*this)(key, value);
  }
  void Finish() const {
    for (auto it = in_.begin(); it != in_.end(); ++it) {
      bool found = false;
      for (const char* k : known_) found = found || it.key() == k;
      if (!found) out_->push_back(JoinField(ctx_, it.key()));
    }
  }

 private:
  const nlohmann::json& in_;
  std::string ctx_;
  std::vector<std::string>* out_;
  std::vector<const char*> known_;
};

// the numeric field at a dotted key ("plant.shift_s"), through nested structs
class NumberFinder {
 public:
  explicit NumberFinder(std::string key) : key_(std::move(key)) {}
  template <class T>
  void operator()(const char* k, T& value) {
    if constexpr (std::is_floating_point_v<T>) {
      if (key_ == k) found = &value;
    } else if constexpr (HasFields<T>::value) {
      const std::string prefix = std::string(k) + ".";
      if (key_.compare(0, prefix.size(), prefix) == 0) {
        NumberFinder inner(key_.substr(prefix.size()));
        RecordFields<T>::Visit(inner, value);
        if (inner.found) found = inner.found;
      }
    }
  }
  template <class T, class U>
  void operator()(const char* k, T& value, const U&) {
    (*this)(k, value);
  }
  double* found = nullptr;

 private:
  std::string key_;
};

}  // namespace record_detail

/// The floating-point field of `c` at `key` (dotted through nested structs: "plant.shift_s"),
/// nullptr if there is none: the searched parameters of an optimization, by name.
template <class C>
double* RecordNumber(C* c, const std::string& key) {
  record_detail::NumberFinder f(key);
  RecordFields<C>::Visit(f, *c);
  return f.found;
}

/// The keys of the object `j` (and of its nested objects) that name no field of C, as
/// "a.b" (a record read strictly refuses them: a misspelt key would otherwise be ignored).
template <class C>
std::vector<std::string> UnknownRecordKeys(const nlohmann::json& j) {
  std::vector<std::string> out;
  if (!j.is_object()) return out;
  C probe;
  record_detail::UnknownKeys u(j, "", &out);
  RecordFields<C>::Visit(u, probe);
  u.Finish();
  return out;
}

/// The fields of `c` as a JSON object.
template <class C>
nlohmann::json ToRecord(const C& c) {
  return record_detail::Writer::Value(c);
}

/// Reads the fields present in `j` into `c` (absent ones keep their value or their Fields
/// default); InputError(source, 0, "field 'a.b': expected ...") on a wrong type.
template <class C>
void FromRecord(const nlohmann::json& j, const std::string& source, C* c) {
  if (!j.is_object()) throw InputError(source, 0, "expected a JSON object of settings");
  record_detail::Reader r(j, source, "");
  RecordFields<C>::Visit(r, *c);
}

}  // namespace ksobi
