#include "dds/type_hash.h"

#include <openssl/evp.h>

#include <map>
#include <mutex>
#include <stdexcept>

#include "idl/msg_definitions.h"

namespace swima::dds {
namespace {

// Names in a type description are rosidl identifiers ([A-Za-z0-9_/]): nothing to escape.
void AppendString(std::string& out, std::string_view s) {
  for (const char c : s)
    if (c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20 ||
        static_cast<unsigned char>(c) >= 0x80)
      throw std::invalid_argument("type description name needs JSON escaping: " + std::string(s));
  out.append("\"").append(s).append("\"");
}

// {"type_name": ..., "fields": [{"name": ..., "type": {"type_id": ..., "capacity": ...,
// "string_capacity": ..., "nested_type_name": ...}}, ...]}: the key order of rosidl's dicts.
void AppendIndividual(std::string& out, const RosIndividualType& t) {
  out += "{\"type_name\": ";
  AppendString(out, t.type_name);
  out += ", \"fields\": [";
  for (std::size_t i = 0; i < t.fields.size(); ++i) {
    const RosField& f = t.fields[i];
    if (i > 0) out += ", ";
    out += "{\"name\": ";
    AppendString(out, f.name);
    out += ", \"type\": {\"type_id\": " + std::to_string(f.type.type_id) +
           ", \"capacity\": " + std::to_string(f.type.capacity) +
           ", \"string_capacity\": " + std::to_string(f.type.string_capacity) +
           ", \"nested_type_name\": ";
    AppendString(out, f.type.nested_type_name);
    out += "}}";
  }
  out += "]}";
}

std::string Sha256Hex(std::string_view data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(data.data(), data.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("EVP_Digest(sha256) failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < size; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 0xf];
  }
  return hex;
}

std::string_view IdlMsgText(const std::string& type_name) {
  for (const idl::MsgDefinition& d : idl::MsgDefinitions())
    if (type_name.size() == d.package.size() + 5 + d.name.size() &&
        type_name.compare(0, d.package.size(), d.package) == 0 &&
        type_name.compare(d.package.size(), 5, "/msg/") == 0 &&
        type_name.compare(d.package.size() + 5, std::string::npos, d.name) == 0)
      return d.text;
  throw std::invalid_argument("idl/ has no .msg for " + type_name);
}

bool InIdl(const std::string& type_name) {
  try {
    IdlMsgText(type_name);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

}  // namespace

std::string TypeHashJson(const RosTypeDescription& description) {
  std::string out = "{\"type_description\": ";
  AppendIndividual(out, description.type_description);
  out += ", \"referenced_type_descriptions\": [";
  for (std::size_t i = 0; i < description.referenced_type_descriptions.size(); ++i) {
    if (i > 0) out += ", ";
    AppendIndividual(out, description.referenced_type_descriptions[i]);
  }
  out += "]}";
  return out;
}

std::string Rihs01TypeHash(const RosTypeDescription& description) {
  return "RIHS01_" + Sha256Hex(TypeHashJson(description));
}

std::string RosTypeNameOf(std::string_view dds) {
  // pkg::msg::dds_::Name_ (rosidl_typesupport's DDS naming)
  const std::size_t first = dds.find("::");
  if (first == std::string_view::npos || first == 0) return {};
  const std::string_view pkg = dds.substr(0, first);
  const std::string_view middle = "::msg::dds_::";
  if (dds.substr(first, middle.size()) != middle) return {};
  std::string_view name = dds.substr(first + middle.size());
  if (name.size() < 2 || name.back() != '_' || name.find(':') != std::string_view::npos) return {};
  name.remove_suffix(1);
  return std::string(pkg) + "/msg/" + std::string(name);
}

const std::string& TypeHashOfDdsType(std::string_view dds_type_name) {
  static std::mutex mutex;
  static std::map<std::string, std::string, std::less<>> hashes;  // "" for a foreign type
  const std::lock_guard lock(mutex);
  if (const auto it = hashes.find(dds_type_name); it != hashes.end()) return it->second;
  const std::string ros = RosTypeNameOf(dds_type_name);
  std::string hash;
  if (!ros.empty() && InIdl(ros)) hash = Rihs01TypeHash(DescribeRosType(ros, IdlMsgText));
  return hashes.emplace(std::string(dds_type_name), std::move(hash)).first->second;
}

std::string TypeHashUserData(std::string_view dds_type_name) {
  const std::string& hash = TypeHashOfDdsType(dds_type_name);
  return hash.empty() ? std::string() : "typehash=" + hash + ";";
}

}  // namespace swima::dds
