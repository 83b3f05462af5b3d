// Numbers as text for machines (CSV, JSON, the --set strings a tool writes
// for another): every one through std::to_chars, so locale-free and in one
// place. Three forms, each what one kind of output has always had:
//   shortest_text       the fewest characters that read back to the same
//                       double (std::to_chars(x)): 0.1, 1e+05, 390.3520269110426
//   significant_text    printf's %.{digits}g (std::to_chars, general,
//                       digits): trajectory.csv's 17 and 12 digits; with
//                       scientific, %.{digits}e
//   round_trip_text     %g with the fewest of 15, 16, 17 significant digits
//                       that reads back the same: the sweeps' CSV columns
// Non-finite values: "nan", "inf", "-inf" ("-nan" from significant_text
// for a NaN with its sign bit set, as printf writes it).
#pragma once

#include <charconv>
#include <string>

namespace marsim {

std::string shortest_text(double x);
// The shortest in one of std::to_chars's forms (json_text: scientific).
std::string shortest_text(double x, std::chars_format format);
std::string significant_text(double x, int digits, std::chars_format format = std::chars_format::general);
std::string round_trip_text(double x);

}  // namespace marsim
