# Tests of transfer functions, presets and pre-integration (CPU only).
volfuse_test(transfer_test LABEL cpu
    SOURCES transfer_function_test.cpp presets_test.cpp preintegration_test.cpp
    LIBS volfuse_transfer)
