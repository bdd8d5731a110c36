showme_add_executable(showme
  SOURCES
    main.cpp
    analyze_command.cpp
    bench_command.cpp
    bench_perception_command.cpp
    bench_planner_command.cpp
    bench_report_command.cpp
    dds_check_command.cpp
    generate_command.cpp
    eval_command.cpp
    perceive_command.cpp
    report_command.cpp
    run_command.cpp
    board_options.cpp
    calibrate_command.cpp
    markers_command.cpp
  DEPENDS showme::showme_analysis showme::showme_dataset showme::showme_dds showme::showme_evaluation showme::showme_executive showme::showme_report showme::showme_video_synthesis showme::showme_perception showme::showme_planner CLI11::CLI11)
