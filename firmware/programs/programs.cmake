# The test programs, shared by the firmware build (firmware/CMakeLists.txt) and the host
# reference build (firmware/host/CMakeLists.txt), which define fw_program() each their way.
# OUTPUTS are files the program writes; the firmware's must equal the host's byte for byte.
fw_program(smoke SOURCES smoke.cpp OUTPUTS smoke.bin)
