// The exception → exit code rule of the CLI (see exit_codes.hpp).
#include "exit_codes.hpp"

#include <exception>
#include <new>
#include <system_error>

#include <volfuse/error.hpp>

namespace volfuse::cli {

int report_current_exception(std::ostream& err) {
    try {
        throw;
    } catch (const UsageError& e) {
        err << "volfuse: " << e.what() << "\n";
        return kExitUsage;
    } catch (const InputError& e) { // GpuMemoryError too: a limit of the scene
        err << "volfuse: " << e.what() << "\n";
        return kExitInput;
    } catch (const GlError& e) {
        err << "volfuse: OpenGL: " << e.what() << "\n";
        return kExitOpenGl;
    } catch (const std::system_error& e) { // a path the system refuses (filesystem_error)
        err << "volfuse: " << e.what() << "\n";
        return kExitInput;
    } catch (const std::bad_alloc&) {
        err << "volfuse: out of memory: the scene needs more host memory than this machine "
               "has; downsample its volumes (volumes[i].downsample) or render a smaller image "
               "(image.size or --size)\n";
        return kExitInput;
    } catch (const std::exception& e) {
        err << "volfuse: internal error: " << e.what()
            << "\n(a bug in volfuse: please report it with the command line and the scene)\n";
        return kExitInternal;
    } catch (...) {
        err << "volfuse: internal error: an exception of unknown type"
            << "\n(a bug in volfuse: please report it with the command line and the scene)\n";
        return kExitInternal;
    }
}

} // namespace volfuse::cli
