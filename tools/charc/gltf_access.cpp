#include "charc/gltf_access.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace kiosk::charc {
namespace {

int components_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;  // matrices are never vertex attributes here
  }
}

int size_of(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<std::int8_t>(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Reads `count` elements of `components` components from a buffer view, checked.
Status read_view(const tinygltf::Model& model, int view_index, std::size_t offset, std::size_t count, int components,
                 int component_type, bool normalized, const std::string& what, std::size_t first_out,
                 std::vector<double>& out) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size())
    return make_error(what + ": buffer view " + std::to_string(view_index) + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    return make_error(what + ": buffer " + std::to_string(view.buffer) + " does not exist");
  const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const std::size_t elem = static_cast<std::size_t>(size_of(component_type)) * static_cast<std::size_t>(components);
  const std::size_t stride = view.byteStride == 0 ? elem : view.byteStride;
  if (stride < elem) return make_error(what + ": byte stride " + std::to_string(stride) + " below the element size");
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    return make_error(what + ": buffer view runs past its buffer");
  if (count > 0) {
    const std::size_t limit = std::numeric_limits<std::size_t>::max() / 4;
    if (count > limit / stride || offset > view.byteLength || (count - 1) * stride + elem > view.byteLength - offset)
      return make_error(what + ": accessor runs past its buffer view");
  }
  const unsigned char* base = data.data() + view.byteOffset + offset;
  const int csize = size_of(component_type);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < components; ++c)
      out[(first_out + i) * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
          component(base + i * stride + static_cast<std::size_t>(c * csize), component_type, normalized);
  return {};
}

Status apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int components, const std::string& what,
                    std::vector<double>& out) {
  const auto& sp = a.sparse;
  if (sp.count <= 0 || static_cast<std::size_t>(sp.count) > a.count)
    return make_error(what + ": sparse count " + std::to_string(sp.count) + " out of range");
  const auto n = static_cast<std::size_t>(sp.count);
  std::vector<double> idx(n);
  if (sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      sp.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return make_error(what + ": sparse indices of a non-integer type");
  if (Status s = read_view(model, sp.indices.bufferView, static_cast<std::size_t>(std::max(0, sp.indices.byteOffset)),
                           n, 1, sp.indices.componentType, false, what + " (sparse indices)", 0, idx);
      !s)
    return s;
  std::vector<double> values(n * static_cast<std::size_t>(components));
  if (Status s = read_view(model, sp.values.bufferView, static_cast<std::size_t>(std::max(0, sp.values.byteOffset)), n,
                           components, a.componentType, a.normalized, what + " (sparse values)", 0, values);
      !s)
    return s;
  for (std::size_t i = 0; i < n; ++i) {
    if (idx[i] < 0 || idx[i] >= static_cast<double>(a.count)) return make_error(what + ": sparse index out of range");
    const auto at = static_cast<std::size_t>(idx[i]);
    for (int c = 0; c < components; ++c)
      out[at * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
          values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)];
  }
  return {};
}

Result<std::vector<double>> read_any(const tinygltf::Model& model, int accessor, int components,
                                     const std::string& what) {
  if (accessor < 0 || static_cast<std::size_t>(accessor) >= model.accessors.size())
    return make_error(what + ": accessor " + std::to_string(accessor) + " does not exist");
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(accessor)];
  if (components_of(a.type) != components)
    return make_error(what + ": accessor " + std::to_string(accessor) + " has " +
                      std::to_string(components_of(a.type)) + " components, expected " + std::to_string(components));
  if (size_of(a.componentType) == 0)
    return make_error(what + ": unknown component type " + std::to_string(a.componentType));
  if (a.count > (std::size_t{1} << 26))
    return make_error(what + ": " + std::to_string(a.count) + " elements is too many");
  std::vector<double> out(a.count * static_cast<std::size_t>(components), 0.0);
  if (a.bufferView >= 0) {
    if (Status s = read_view(model, a.bufferView, a.byteOffset, a.count, components, a.componentType, a.normalized,
                             what, 0, out);
        !s)
      return s.error();
  }
  if (a.sparse.isSparse) {
    if (Status s = apply_sparse(model, a, components, what, out); !s) return s.error();
  }
  return out;
}

}  // namespace

Result<std::vector<float>> read_floats(const tinygltf::Model& model, int accessor, int components,
                                       const std::string& what) {
  auto raw = read_any(model, accessor, components, what);
  if (!raw) return raw.error();
  std::vector<float> out(raw->size());
  for (std::size_t i = 0; i < raw->size(); ++i) {
    out[i] = static_cast<float>((*raw)[i]);
    if (!std::isfinite(out[i])) return make_error(what + ": element " + std::to_string(i) + " is not finite");
  }
  return out;
}

Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int accessor, int components,
                                              const std::string& what) {
  if (accessor >= 0 && static_cast<std::size_t>(accessor) < model.accessors.size()) {
    const int t = model.accessors[static_cast<std::size_t>(accessor)].componentType;
    if (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      return make_error(what + ": must be unsigned integers");
  }
  auto raw = read_any(model, accessor, components, what);
  if (!raw) return raw.error();
  std::vector<std::uint32_t> out(raw->size());
  for (std::size_t i = 0; i < raw->size(); ++i) out[i] = static_cast<std::uint32_t>((*raw)[i]);
  return out;
}

const tinygltf::Value* member(const tinygltf::Value& v, const std::string& key) {
  if (!v.IsObject() || !v.Has(key)) return nullptr;
  return &v.Get(key);
}

const tinygltf::Value* object_member(const tinygltf::Value& v, const std::string& key) {
  const auto* m = member(v, key);
  return m && m->IsObject() ? m : nullptr;
}

const tinygltf::Value* array_member(const tinygltf::Value& v, const std::string& key) {
  const auto* m = member(v, key);
  return m && m->IsArray() ? m : nullptr;
}

std::optional<int> int_member(const tinygltf::Value& v, const std::string& key) {
  const auto* m = member(v, key);
  if (!m || !m->IsNumber()) return std::nullopt;
  const double d = m->GetNumberAsDouble();
  if (!(d >= -1e9 && d <= 1e9)) return std::nullopt;
  return static_cast<int>(d);
}

std::optional<double> number_member(const tinygltf::Value& v, const std::string& key) {
  const auto* m = member(v, key);
  if (!m || !m->IsNumber()) return std::nullopt;
  return m->GetNumberAsDouble();
}

std::optional<std::string> string_member(const tinygltf::Value& v, const std::string& key) {
  const auto* m = member(v, key);
  if (!m || !m->IsString()) return std::nullopt;
  return m->Get<std::string>();
}

const tinygltf::Value* element(const tinygltf::Value& array, std::size_t i) {
  if (!array.IsArray() || i >= array.ArrayLen()) return nullptr;
  return &array.Get(static_cast<int>(i));
}

}  // namespace kiosk::charc
