#pragma once
// Plausibility checks the readers share: numbers that parse but cannot be right for a dog on a
// force plate, reported where they are (file, line, column) with the likely cause, instead of
// surfacing stages later as a filter or contact-detection failure.

#include <string>

namespace quadwalk {

enum class RecordKind { force, markers };

// Force plates sample at 20 Hz - 100 kHz, motion capture at 5 Hz - 20 kHz; a rate outside is
// almost always a time column in ms or us, or a wrong FREQUENCY/DataRate in the header.
inline constexpr double kForceRateMin_hz = 20.0, kForceRateMax_hz = 100000.0;
inline constexpr double kMarkerRateMin_hz = 5.0, kMarkerRateMax_hz = 20000.0;

// InputError naming file, line, column and field unless rate_hz is in the range for `kind`.
void check_sampling_rate(double rate_hz, RecordKind kind, const std::string& file, long line = 0,
                         long column = 0, const std::string& field = "");

// Marker coordinates beyond this many metres from the origin are not a gait lab's; the usual
// cause is a file in millimetres.
inline constexpr double kMarkerMaxAbs_m = 100.0;

}  // namespace quadwalk
