add_library(snell_vk STATIC
  result_name.cpp context_instance.cpp context_device.cpp memory.cpp pipeline.cpp timestamps.cpp)
target_link_libraries(snell_vk PUBLIC snell_base Vulkan::Vulkan)
