# Numbers and JSON as text (std::to_chars), below every layer that writes
# them for a machine: the atmosphere's fit report, the summaries, the
# trajectory and sweep CSVs, the log tools.
marsim_library(marsim_text sim/text SOURCES number_text.cc json_text.cc)
target_link_libraries(marsim_text PRIVATE nlohmann_json::nlohmann_json)  # json_text.cc only
marsim_gtest(number_text_test test/number_text_test.cc DEPENDS marsim_text)
marsim_gtest(json_text_test test/json_text_test.cc DEPENDS marsim_text nlohmann_json::nlohmann_json)
