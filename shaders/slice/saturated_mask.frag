// Early termination for the cell slicer: drawn over the footprint of the next slabs into a
// framebuffer holding only the stencil, it keeps the fragments whose pixel has already
// reached the termination opacity, and the stencil op marks them (blending alone cannot
// stop a pixel). The slabs and mesh faces after it are drawn where the stencil is unmarked.
// Defines: TERMINATION_ALPHA.
#include "common/bindings.h"

layout(binding = VF_UNIT_ACCUMULATED) uniform sampler2D u_accumulated; // the colour so far

void main() {
    if (texelFetch(u_accumulated, ivec2(gl_FragCoord.xy), 0).a < TERMINATION_ALPHA)
        discard;
}
