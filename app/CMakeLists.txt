# The wingbeat program: parses the command line and parameters, wires the layers. No numerics.
# The git commit of `wingbeat --version`: a small generated source, rewritten at each build only
# when the commit changes (app/git_commit.cmake).
set(WINGBEAT_GIT_COMMIT_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(wingbeat_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${WINGBEAT_GIT_COMMIT_SOURCE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${WINGBEAT_GIT_COMMIT_SOURCE} VERBATIM)
add_executable(wingbeat main.cpp command_line.cpp case_command.cpp post_commands.cpp ${WINGBEAT_GIT_COMMIT_SOURCE}
               flusi_command_line.cpp flusi_post_fields.cpp run.cpp physics.cpp post.cpp post_files.cpp post_turbulence.cpp post_fields.cpp
               post_run.cpp post_campaign.cpp post_campaign_free.cpp
               campaign.cpp campaign_task.cpp campaign_slurm.cpp campaign_process.cpp)
add_dependencies(wingbeat wingbeat_git_commit)
target_include_directories(wingbeat PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wingbeat PRIVATE wingbeat::all wingbeat_warnings)
target_compile_definitions(wingbeat PRIVATE WINGBEAT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(wingbeat PRIVATE WINGBEAT_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/app/scripts"
                                            WINGBEAT_CASES_DIR="${PROJECT_SOURCE_DIR}/app/cases")
