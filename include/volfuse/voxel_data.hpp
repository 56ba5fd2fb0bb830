// Voxel values in the type they were stored in, owned in memory or mapped from a file.
//
// Readers keep a file's voxels in their own type (uint8 CT stays one byte a voxel) and map
// uncompressed payloads in the machine's byte order read-only from the file, so that the
// page cache holds them, not the process's private memory (DESIGN.md §1, "Host memory").
// The values never change once made: copies share them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace volfuse {

// The type of a voxel, in a file or in memory.
enum class VoxelType { U8, I8, U16, I16, U32, I32, F32, F64 };

const char* voxel_type_name(VoxelType type);
std::size_t voxel_type_size(VoxelType type);
// True for the integer types.
bool integer_voxel_type(VoxelType type);

template <class T> constexpr VoxelType voxel_type_of() {
    if constexpr (std::is_same_v<T, std::uint8_t>)
        return VoxelType::U8;
    else if constexpr (std::is_same_v<T, std::int8_t>)
        return VoxelType::I8;
    else if constexpr (std::is_same_v<T, std::uint16_t>)
        return VoxelType::U16;
    else if constexpr (std::is_same_v<T, std::int16_t>)
        return VoxelType::I16;
    else if constexpr (std::is_same_v<T, std::uint32_t>)
        return VoxelType::U32;
    else if constexpr (std::is_same_v<T, std::int32_t>)
        return VoxelType::I32;
    else if constexpr (std::is_same_v<T, float>)
        return VoxelType::F32;
    else {
        static_assert(std::is_same_v<T, double>, "not a voxel type");
        return VoxelType::F64;
    }
}

// Calls f(T{}) with T the C++ type of `type`, returning what f returns.
template <class F> decltype(auto) with_voxel_type(VoxelType type, F&& f) {
    switch (type) {
    case VoxelType::U8:
        return f(std::uint8_t{});
    case VoxelType::I8:
        return f(std::int8_t{});
    case VoxelType::U16:
        return f(std::uint16_t{});
    case VoxelType::I16:
        return f(std::int16_t{});
    case VoxelType::U32:
        return f(std::uint32_t{});
    case VoxelType::I32:
        return f(std::int32_t{});
    case VoxelType::F32:
        return f(float{});
    case VoxelType::F64:
        break;
    }
    return f(double{});
}

class VoxelData {
public:
    VoxelData() = default;
    // Float voxels (procedural volumes, converted files).
    VoxelData(std::vector<float> values) : VoxelData(owned(std::move(values))) {}

    // Voxels of any type, owned.
    template <class T> static VoxelData owned(std::vector<T> values) {
        auto keep = std::make_shared<const std::vector<T>>(std::move(values));
        return VoxelData(voxel_type_of<T>(), keep->data(), keep->size(), keep, false);
    }
    // `count` voxels of `type` at `data` (aligned for the type), valid while `keeper`
    // lives; `mapped` says they are a file's pages (what mapped() reports).
    static VoxelData view(VoxelType type, const void* data, std::size_t count,
                          std::shared_ptr<const void> keeper, bool mapped) {
        return VoxelData(type, data, count, std::move(keeper), mapped);
    }

    VoxelType type() const { return type_; }
    std::size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    std::size_t bytes() const { return count_ * voxel_type_size(type_); }
    bool mapped() const { return mapped_; }

    // Voxel i as float (exact for every type but 32-bit integers past 2^24 and float64).
    float operator[](std::size_t i) const {
        return with_voxel_type(
            type_, [&](auto t) { return float(static_cast<const decltype(t)*>(data_)[i]); });
    }
    // Calls f(std::span<const T>) over the voxels in their own type; returns what f returns.
    template <class F> decltype(auto) visit(F&& f) const {
        return with_voxel_type(type_, [&](auto t) {
            using T = decltype(t);
            return f(std::span<const T>(static_cast<const T*>(data_), count_));
        });
    }
    std::vector<float> to_floats() const;

private:
    VoxelData(VoxelType type, const void* data, std::size_t count,
              std::shared_ptr<const void> keeper, bool mapped)
        : type_(type), data_(data), count_(count), keeper_(std::move(keeper)), mapped_(mapped) {}

    VoxelType type_ = VoxelType::F32;
    const void* data_ = nullptr;
    std::size_t count_ = 0;
    std::shared_ptr<const void> keeper_;
    bool mapped_ = false;
};

} // namespace volfuse
