add_subdirectory(cli)
if(PAYNTER_GUI)
  add_subdirectory(gui)
endif()
