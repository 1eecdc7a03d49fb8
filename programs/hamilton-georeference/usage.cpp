// The text of hamilton-georeference --help: a manual page.
#include "options.hpp"

namespace georeference {

const char* const usage_text = R"(NAME
    hamilton-georeference - place a scanner's returns on the earth from an SBET trajectory

SYNOPSIS
    hamilton-georeference --trajectory FILE.sbet --points FILE --output FILE.las|FILE.csv
        [--points-format las|csv|binary|optech-csd] [--boresight ROLL,PITCH,YAW]
        [--lever-arm X,Y,Z] [--time-offset SECONDS]
        [--crs utm|utm:ZONE{N|S}|ecef|geodetic|enu:LAT,LON,H] [--interpolation spline|slerp]
        [--gps-week WEEK] [--outside fail|drop] [--threads N] [--wander minus|plus]
        [--uncertainty BUDGET [--smrmsg FILE]] [--config FILE] [--no-progress]
    hamilton-georeference --help

DESCRIPTION
    Reads an Applanix SBET (17 little-endian doubles an epoch: GPS seconds of week, latitude,
    longitude, height, velocity, roll, pitch, platform heading, wander angle, ...) and a file of
    returns in the scanner's frame with their times, and writes each return in the mapping frame:

        x = r_ins(t') + R_b^e(t') (R_s^b p + a),   t' = t + dt

    in ECEF, the trajectory interpolated at t' (a C2 attitude spline and cubic Hermite positions
    from the SBET's velocities, or SLERP and linear positions), then converted to geodetic
    coordinates, UTM or a local east-north-up frame per return. No flat-earth or single
    convergence shortcut is taken anywhere: the result is exact to the interpolation.

    Input is streamed in chunks of 262144 returns; memory stays bounded whatever its size. The
    output is written to FILE.tmp beside the target and renamed to FILE only on success.

OPTIONS
    --trajectory FILE    The SBET. Times in GPS seconds of week (a week rollover is unwrapped).
                         Optional with --points-format optech-csd, whose pulses carry their own
                         INS solution; given, it replaces that solution.
    --points FILE        The returns. Their times are in the trajectory's time base.
    --points-format F    binary: records of four little-endian doubles, time, x, y, z (metres,
                         sensor frame). csv: a header line naming time,x,y,z (any order; other
                         columns are carried into CSV output, and intensity, return_number,
                         number_of_returns, classification, scan_angle, user_data,
                         point_source_id, red, green, blue, nir into LAS output; fields may
                         be quoted, "a, ""b"""). las: LAS 1.0-1.4, point formats 0-10 (not
                         LAZ), sensor-frame coordinates and GPS time (adjusted standard time
                         needs --gps-week). optech-csd: Optech's CSD, range and
                         scan angle per pulse, its calibration and GPS week in the header.
                         Default: from the extension (.las, .csv, .csd; otherwise binary).
    --boresight R,P,Y    Boresight angles in degrees: R_s^b = R_z(Y) R_y(P) R_x(R), sensor to
                         body (the INS's roll-pitch-heading convention). Default 0,0,0; for
                         optech-csd the file's misalignment plus IMU offsets.
    --lever-arm X,Y,Z    The sensor's origin in the body frame (x forward, y right, z down),
                         metres, from the INS's reference point. Default 0,0,0.
    --time-offset DT     Seconds: INS time = sensor time + DT. Default 0.
    --crs C              utm: UTM in the zone of the trajectory's first epoch (easting,
                         northing, ellipsoidal height; WGS 84 / UTM zone NN{N|S}).
                         utm:33N, utm:19S: that zone. ecef: WGS 84 geocentric X, Y, Z.
                         geodetic: longitude, latitude (degrees), ellipsoidal height (m).
                         enu:LAT,LON,H: east, north, up from that point (degrees, degrees,
                         metres). Default utm.
    --interpolation I    spline (default): C2 attitude spline, Hermite positions. slerp: SLERP
                         between epochs, linear positions (PDAL's and most tools' way).
    --gps-week WEEK      Write GPS time as adjusted standard GPS time, 604800 WEEK + seconds -
                         1e9 (LAS global encoding bit 0). Default: seconds of week (for
                         optech-csd the file's week is used).
    --outside O          fail (default): a return whose INS time is outside the trajectory's
                         span is an error naming it. drop: such returns are left out and
                         counted on stderr.
    --threads N          Threads to compute on. Default: every hardware thread. The output does
                         not depend on it.
    --wander W           minus (default): true heading = platform heading - wander angle, as
                         Applanix and PDAL have it. plus: + wander angle.
    --uncertainty BUDGET Each return's THU95 and TVU95 (m, NOAA's 95 % convention) from the 1σ
                         of every input in the BUDGET file (key = value lines: position_north,
                         position_east, position_down, lever_arm_x, lever_arm_y, lever_arm_z,
                         range in metres; roll, pitch, heading, boresight_roll, boresight_pitch,
                         boresight_yaw, scan_angle, beam_divergence in degrees; time_offset in
                         seconds), propagated by the georeferencing equation's Jacobian: CSV
                         columns thu95,tvu95 after time, LAS extra bytes of those names.
    --smrmsg FILE        With --uncertainty: the position and attitude σ per epoch from the
                         SBET's smrmsg accuracy file (RMS taken as 1σ, interpolated linearly,
                         the ends held), in place of the budget's.
    --config FILE        key = value lines with the keys of these options (without --; '#'
                         starts a comment); options on the command line win.
    --no-progress        No progress bar (there is none unless stderr is a terminal).
    --help               This text.

OUTPUT
    LAS: version 1.4, point format 6, or 7 when the input has colour (red, green, blue), 8 with
    near infrared as well; scale 1 mm (1e-8 degree for geodetic), an offset near the data, the
    CRS as an OGC WKT record (LASF_Projection 2112; global encoding bit 4), GPS time t + DT. LAS
    or Optech input carries intensity, returns, classification, flags, scan angle, user data,
    point source and colour through (not waveform packets or extra bytes).
    CSV: a header line, then x,y,z,time (longitude,latitude,height,time for geodetic) and the
    carried columns (red,green,blue[,nir] last where a LAS input has colour), numbers in the
    shortest form that reads back exactly.

EXIT STATUS
    0 on success; 1 when an input cannot be read or is wrong (the message names the file and the
    record), or the output cannot be written; 2 for a mistake in the options. On failure no
    output file is left.

EXAMPLES
    hamilton-georeference --trajectory flight.sbet --points line1.bin --boresight 0.1,-0.05,0.2 \
        --lever-arm 0.3,-0.1,0.5 --crs utm:32N --gps-week 2345 --output line1.las
    hamilton-georeference --points sample.csd --crs geodetic --output sample.csv

SEE ALSO
    docs/command_line.md in hamilton's sources: a survey step by step, the frames, and checks.
)";

}  // namespace georeference
