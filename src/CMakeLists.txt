# One library per folder; see DESIGN.md §3 for which may use which.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(transfer)
add_subdirectory(scene)
add_subdirectory(reference)
add_subdirectory(fusion)
add_subdirectory(gl)
add_subdirectory(render)
