# driver audio: ALSA capture (AudioCaptureNodelet), the fake sound card (ALSA ioplug plugin
# `binloc_fake` + its producer FakeAudioDevice) and the nodelets/tools around them.
find_package(ALSA REQUIRED)

# ROS-free library: formats, the fake card's shared-memory ring and producer, test patterns,
# capture timestamps, the ALSA capture loop.
add_library(binloc_audio
  sample_format.cpp
  fake_audio_ring.cpp
  fake_audio_device.cpp
  test_pattern.cpp
  capture_clock.cpp
  alsa_capture.cpp)
#catkin_lint: ignore_once external_interface_path (alsa_capture.h includes alsa/asoundlib.h)
target_include_directories(binloc_audio PUBLIC ${ALSA_INCLUDE_DIRS})
target_link_libraries(binloc_audio ${ALSA_LIBRARIES} rt)

# The fake sound card: alsa-lib dlopens libasound_module_pcm_binloc_fake.so by the absolute path
# written into the generated configuration. -DPIC makes SND_PCM_PLUGIN_SYMBOL use the dynamic
# symbol scheme (without it loading fails with "undefined symbol: snd_dlsym_start"). Hidden
# visibility keeps the plugin's copy of the ring code from interposing on binloc_audio's.
add_library(asound_module_pcm_binloc_fake MODULE fake_pcm_plugin.cpp fake_audio_ring.cpp sample_format.cpp)
target_compile_definitions(asound_module_pcm_binloc_fake PRIVATE PIC)
target_include_directories(asound_module_pcm_binloc_fake PRIVATE ${ALSA_INCLUDE_DIRS})
target_link_libraries(asound_module_pcm_binloc_fake ${ALSA_LIBRARIES} rt)
set_target_properties(asound_module_pcm_binloc_fake PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib)
set(BINLOC_FAKE_PLUGIN_PATH ${CATKIN_DEVEL_PREFIX}/lib/libasound_module_pcm_binloc_fake.so)
set(BINLOC_ALSA_CONFIG ${CATKIN_DEVEL_PREFIX}/share/${PROJECT_NAME}/alsa/binloc_fake.conf)
configure_file(${PROJECT_SOURCE_DIR}/alsa/binloc_fake.conf.in ${BINLOC_ALSA_CONFIG} @ONLY)
catkin_add_env_hooks(50.binloc_fake_audio SHELLS sh DIRECTORY ${PROJECT_SOURCE_DIR}/alsa)

# Producer tool: writes test patterns into the fake card, injects faults, checks raw captures.
add_executable(binloc_fake_audio_feeder ${PROJECT_SOURCE_DIR}/src/audio/fake_audio_feeder_main.cpp)
target_link_libraries(binloc_fake_audio_feeder binloc_audio binloc_drivers_cli)

# Nodelets: AudioCaptureNodelet (ALSA -> BinauralAudio), FakeAudioNodelet (renderer -> fake card).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(binloc_audio_nodelets audio_capture_nodelet.cpp fake_audio_nodelet.cpp)
target_link_libraries(binloc_audio_nodelets binloc_audio ${catkin_LIBRARIES} Eigen3::Eigen)
add_dependencies(binloc_audio_nodelets ${catkin_EXPORTED_TARGETS})

# Whole-run benchmark (make bench runs every *_bench): a launch of the fake card, the capture
# nodelet and a probe node; the script lands in devel/lib/binloc_drivers.
add_library(binloc_audio_bench_nodelets ${PROJECT_SOURCE_DIR}/bench/audio_latency_probe_nodelet.cpp)
target_link_libraries(binloc_audio_bench_nodelets ${catkin_LIBRARIES})
add_dependencies(binloc_audio_bench_nodelets ${catkin_EXPORTED_TARGETS})
add_executable(audio_latency_probe ${PROJECT_SOURCE_DIR}/bench/audio_latency_probe.cpp)
target_link_libraries(audio_latency_probe binloc_audio ${catkin_LIBRARIES})
add_dependencies(audio_latency_probe ${catkin_EXPORTED_TARGETS})
configure_file(${PROJECT_SOURCE_DIR}/bench/audio_capture_bench.in ${CMAKE_CURRENT_BINARY_DIR}/audio_capture_bench @ONLY)
file(COPY ${CMAKE_CURRENT_BINARY_DIR}/audio_capture_bench DESTINATION ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME}
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_audio
    ${PROJECT_SOURCE_DIR}/test/audio/test_sample_format.cpp
    ${PROJECT_SOURCE_DIR}/test/audio/test_fake_audio_ring.cpp
    ${PROJECT_SOURCE_DIR}/test/audio/test_capture_clock.cpp)
  target_link_libraries(test_audio binloc_audio gtest_main)
  # AlsaCapture on the fake card in-process (real time, ~2 s): its own main sets ALSA_CONFIG_PATH.
  catkin_add_gtest(test_alsa_capture ${PROJECT_SOURCE_DIR}/test/audio/test_alsa_capture.cpp)
  target_link_libraries(test_alsa_capture binloc_audio)
  target_compile_definitions(test_alsa_capture PRIVATE BINLOC_TEST_ALSA_CONFIG="${BINLOC_ALSA_CONFIG}")
  add_dependencies(test_alsa_capture asound_module_pcm_binloc_fake)

  # rostests: the nodelet against the fake card; one checker executable (it owns the card's
  # producer), one suite per .test file.
  find_package(rostest REQUIRED)
  catkin_add_executable_with_gtest(audio_capture_rostest ${PROJECT_SOURCE_DIR}/test/audio/audio_capture_rostest.cpp
    EXCLUDE_FROM_ALL)
  target_link_libraries(audio_capture_rostest binloc_audio ${catkin_LIBRARIES})
  add_dependencies(audio_capture_rostest ${catkin_EXPORTED_TARGETS})
  foreach(test capture_rate capture_fake_s16 capture_fake_s32 capture_fake_float capture_errors fake_audio_chain
      fake_audio_faults)
    add_rostest(${PROJECT_SOURCE_DIR}/test/audio/${test}.test
      DEPENDENCIES audio_capture_rostest binloc_audio_nodelets binloc_fake_audio_feeder asound_module_pcm_binloc_fake)
  endforeach()
  # arecord against the fake card: paced in real time, the contiguous pattern.
  catkin_add_nosetests(${PROJECT_SOURCE_DIR}/test/audio/test_arecord.py
    DEPENDENCIES binloc_fake_audio_feeder asound_module_pcm_binloc_fake)
endif()
