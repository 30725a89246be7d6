#pragma once
// PLY's scalar types and their bytes, shared by the PLY reader and writer. Internal to the core.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace arap {

enum class PlyType : std::uint8_t { None, Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

enum class PlyEncoding : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

// Bytes of a value of `type` in a binary body (0 for None).
inline int plyTypeBytes(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
    case PlyType::None:
      return 0;
  }
  return 0;
}

inline bool isPlyFloat(PlyType type) { return type == PlyType::Float32 || type == PlyType::Float64; }

// Whether `value` can be stored as `type` (a float within float's range, an integer within its type's), so that
// what is read can be written back.
inline bool fitsPlyType(double value, PlyType type) {
  switch (type) {
    case PlyType::Int8: return value >= -128 && value <= 127;
    case PlyType::UInt8: return value >= 0 && value <= 255;
    case PlyType::Int16: return value >= -32768 && value <= 32767;
    case PlyType::UInt16: return value >= 0 && value <= 65535;
    case PlyType::Int32: return value >= -2147483648.0 && value <= 2147483647.0;
    case PlyType::UInt32: return value >= 0 && value <= 4294967295.0;
    case PlyType::Float32: return std::abs(value) <= 3.4028234663852886e38;
    case PlyType::Float64: return std::isfinite(value);
    case PlyType::None: return false;
  }
  return false;
}

// The name of `type` as a PLY header writes it.
inline const char* plyTypeName(PlyType type) {
  switch (type) {
    case PlyType::Int8: return "char";
    case PlyType::UInt8: return "uchar";
    case PlyType::Int16: return "short";
    case PlyType::UInt16: return "ushort";
    case PlyType::Int32: return "int";
    case PlyType::UInt32: return "uint";
    case PlyType::Float32: return "float";
    case PlyType::Float64: return "double";
    case PlyType::None: return "none";
  }
  return "none";
}

// The value of `type` stored at `bytes`, in the file's byte order (`swap`: big-endian on this little-endian host).
inline double decodePlyValue(const char* bytes, PlyType type, bool swap) {
  unsigned char raw[8];
  const int size = plyTypeBytes(type);
  for (int k = 0; k < size; ++k) raw[k] = static_cast<unsigned char>(bytes[swap ? size - 1 - k : k]);
  switch (type) {
    case PlyType::Int8: {
      std::int8_t v;
      std::memcpy(&v, raw, 1);
      return v;
    }
    case PlyType::UInt8:
      return raw[0];
    case PlyType::Int16: {
      std::int16_t v;
      std::memcpy(&v, raw, 2);
      return v;
    }
    case PlyType::UInt16: {
      std::uint16_t v;
      std::memcpy(&v, raw, 2);
      return v;
    }
    case PlyType::Int32: {
      std::int32_t v;
      std::memcpy(&v, raw, 4);
      return v;
    }
    case PlyType::UInt32: {
      std::uint32_t v;
      std::memcpy(&v, raw, 4);
      return v;
    }
    case PlyType::Float32: {
      float v;
      std::memcpy(&v, raw, 4);
      return v;
    }
    case PlyType::Float64: {
      double v;
      std::memcpy(&v, raw, 8);
      return v;
    }
    case PlyType::None:
      return 0;
  }
  return 0;
}

// Stores `value` as `type` at `bytes` in the file's byte order: rounded to the nearest float or integer.
inline void encodePlyValue(double value, PlyType type, bool swap, char* bytes) {
  unsigned char raw[8] = {};
  const auto integer = static_cast<long long>(std::llround(value));
  switch (type) {
    case PlyType::Int8: {
      const auto v = static_cast<std::int8_t>(integer);
      std::memcpy(raw, &v, 1);
      break;
    }
    case PlyType::UInt8: {
      const auto v = static_cast<std::uint8_t>(integer);
      std::memcpy(raw, &v, 1);
      break;
    }
    case PlyType::Int16: {
      const auto v = static_cast<std::int16_t>(integer);
      std::memcpy(raw, &v, 2);
      break;
    }
    case PlyType::UInt16: {
      const auto v = static_cast<std::uint16_t>(integer);
      std::memcpy(raw, &v, 2);
      break;
    }
    case PlyType::Int32: {
      const auto v = static_cast<std::int32_t>(integer);
      std::memcpy(raw, &v, 4);
      break;
    }
    case PlyType::UInt32: {
      const auto v = static_cast<std::uint32_t>(integer);
      std::memcpy(raw, &v, 4);
      break;
    }
    case PlyType::Float32: {
      const auto v = static_cast<float>(value);
      std::memcpy(raw, &v, 4);
      break;
    }
    case PlyType::Float64:
      std::memcpy(raw, &value, 8);
      break;
    case PlyType::None:
      break;
  }
  const int size = plyTypeBytes(type);
  for (int k = 0; k < size; ++k) bytes[k] = static_cast<char>(raw[swap ? size - 1 - k : k]);
}

}  // namespace arap
