// The renderers' binding table (texture units, image units, uniform blocks, storage
// buffers): shaders/common/bindings.h, the one file the GLSL sources include as well.
#pragma once

#include "shaders/common/bindings.h"
