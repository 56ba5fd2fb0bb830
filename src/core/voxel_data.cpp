// Voxel type names and sizes; VoxelData's conversion to float.
#include <volfuse/voxel_data.hpp>

namespace volfuse {

const char* voxel_type_name(VoxelType type) {
    switch (type) {
    case VoxelType::U8:
        return "uint8";
    case VoxelType::I8:
        return "int8";
    case VoxelType::U16:
        return "uint16";
    case VoxelType::I16:
        return "int16";
    case VoxelType::U32:
        return "uint32";
    case VoxelType::I32:
        return "int32";
    case VoxelType::F32:
        return "float32";
    case VoxelType::F64:
        return "float64";
    }
    return "?";
}

std::size_t voxel_type_size(VoxelType type) {
    switch (type) {
    case VoxelType::U8:
    case VoxelType::I8:
        return 1;
    case VoxelType::U16:
    case VoxelType::I16:
        return 2;
    case VoxelType::U32:
    case VoxelType::I32:
    case VoxelType::F32:
        return 4;
    case VoxelType::F64:
        return 8;
    }
    return 0;
}

bool integer_voxel_type(VoxelType type) {
    return type != VoxelType::F32 && type != VoxelType::F64;
}

std::vector<float> VoxelData::to_floats() const {
    return visit([](auto voxels) { return std::vector<float>(voxels.begin(), voxels.end()); });
}

} // namespace volfuse
