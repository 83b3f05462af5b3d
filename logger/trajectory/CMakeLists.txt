# trajectory.csv from a flight's telemetry, and the output files written
# whole or not at all: marsim-solo and the logger alike. Pure: no LCM, no
# flight.
marsim_library(marsim_trajectory logger/trajectory SOURCES trajectory_csv.cc output_file.cc
               DEPENDS PUBLIC marsim_model PRIVATE marsim_taylor marsim_text)  # PUBLIC: trajectory_csv.h takes the model's records
marsim_gtest(trajectory_csv_test test/trajectory_csv_test.cc DEPENDS marsim_trajectory)
