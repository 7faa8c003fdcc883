foreach(tool ssl-vision-fuse ssl-plan-freekick ssl-radio ssl-logcut ssl-evaluate)
  add_subdirectory(${tool})
endforeach()
