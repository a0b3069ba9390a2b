# libFuzzer targets (tools/fuzz builds them with clang in build-fuzz, RSTATION_FUZZ=ON): each
# tests/fuzz/TARGET_fuzz.cpp linked with -fsanitize=fuzzer as fuzz_TARGET. The ordinary build
# replays their regression corpus instead (tests/CMakeLists.txt, fuzz_replay_TARGET).
file(GLOB RSTATION_FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${RSTATION_FUZZ_TARGET_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" corpus ${name})
  add_executable(fuzz_${corpus} ${src})
  target_link_options(fuzz_${corpus} PRIVATE -fsanitize=fuzzer)
  if(corpus STREQUAL "script")
    target_link_libraries(fuzz_${corpus} PRIVATE rstation_editor)
  else()
    target_link_libraries(fuzz_${corpus} PRIVATE rstation_engine)
  endif()
endforeach()
