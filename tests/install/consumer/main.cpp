// Renders the built-in demo scene with the GL renderer the library picks for it, through the
// installed public headers only, checks that something was drawn and writes the PNG.
// Usage: volfuse_consumer OUT.png
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <volfuse/image.hpp>
#include <volfuse/renderer.hpp>
#include <volfuse/scene_loader.hpp>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: volfuse_consumer OUT.png\n");
        return 2;
    }
    try {
        volfuse::Scene scene = volfuse::demo_scene();
        scene.width = 64; // the demo is square, so its camera fits this size too
        scene.height = 64;
        const std::string name = volfuse::default_renderer(scene);
        std::unique_ptr<volfuse::Renderer> renderer = volfuse::make_renderer(name);
        renderer->set_scene(scene);
        const volfuse::Frame frame = renderer->render(scene.camera);
        // An empty frame is the background alone: count the pixels that differ from it.
        const glm::vec4 background(scene.background);
        int drawn = 0;
        for (const glm::vec4& pixel : frame.image.pixels) {
            const glm::vec3 d = glm::abs(glm::vec3(pixel) - glm::vec3(background));
            if (std::fmax(d.x, std::fmax(d.y, d.z)) > 1.0f / 255.0f)
                ++drawn;
        }
        volfuse::write_png(argv[1], frame.image);
        std::printf("%s on %s: %dx%d, %d of %zu pixels drawn, wrote %s\n", name.c_str(),
                    volfuse::gl_device().c_str(), frame.image.width, frame.image.height, drawn,
                    frame.image.pixels.size(), argv[1]);
        if (frame.image.width != 64 || frame.image.height != 64 || drawn == 0) {
            std::fprintf(stderr, "volfuse_consumer: the frame is empty or of the wrong size\n");
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volfuse_consumer: %s\n", e.what());
        return 1;
    }
    return 0;
}
