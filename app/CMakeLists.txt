# The wingbeat program: parses the command line and parameters, wires the layers. No numerics.
add_executable(wingbeat main.cpp flusi_command_line.cpp run.cpp physics.cpp post.cpp post_files.cpp post_turbulence.cpp post_fields.cpp post_run.cpp post_campaign.cpp post_campaign_free.cpp
               campaign.cpp campaign_task.cpp campaign_slurm.cpp campaign_process.cpp)
target_link_libraries(wingbeat PRIVATE wingbeat::all wingbeat_warnings)
target_compile_definitions(wingbeat PRIVATE WINGBEAT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(wingbeat PRIVATE WINGBEAT_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/app/scripts")
