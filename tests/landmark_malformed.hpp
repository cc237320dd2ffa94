#pragma once
// Malformed landmark files, each with the line its error must name: wrong counts, NaN, text,
// truncated rows, missing columns, duplicate indices, all-coincident points, coincident pupils,
// a face upside down. The reader tests parse them; the command tests run them through every
// command that reads landmarks.
#include <string>
#include <vector>

#include "landmark_faces.hpp"
#include "landmark_files.hpp"

namespace fapkit::test {

struct MalformedLandmarks {
  std::string name;  // file name, its extension as a user would have it
  std::string text;
  std::string expected;  // part of the message
  int line = 0;
};

inline const std::vector<MalformedLandmarks>& malformed_landmark_files() {
  static const std::vector<MalformedLandmarks> table = [] {
    const std::vector<Vec2> points = present(ibug68_on(default_face()));
    const std::vector<Vec2> fewer(points.begin(), points.end() - 1);
    std::string nan_pts = pts_text(points);
    nan_pts.replace(nan_pts.find('\n', nan_pts.find("{\n") + 2) + 1, 1, "nan 1\n");
    std::string unclosed = pts_text(points);
    unclosed.erase(unclosed.rfind('}'));
    std::vector<Vec2> shut = points;  // each eye's corners on one spot: the two pupils coincide
    for (int i : {36, 39, 42, 45}) shut[std::size_t(i)] = {0, 0};
    const std::string ck = ckplus_text(points);

    OpenFaceColumns columns;
    columns.every_block = false;
    columns.with_3d = false;
    OpenFaceRow row;
    row.model = ibug68_model(default_face());
    const std::string header = openface_header(columns), line = openface_line(row, columns);
    std::string truncated = line.substr(0, line.size() / 2) + "\n";
    std::string no_y = header;
    no_y.replace(no_y.find("y_0,"), 4, "q_0,");
    std::string text_field = line;
    const std::size_t x3 = [&] {  // the field of x_3 in the row
      std::size_t field = 0, at = 0;
      const std::size_t column = std::size_t(std::count(header.begin(), header.begin() + long(header.find("x_3,")), ','));
      while (field < column) at = text_field.find(',', at) + 1, ++field;
      return at + 1;
    }();
    text_field.replace(x3, text_field.find(',', x3) - x3, "left");
    std::string twice = header;
    twice.replace(twice.find("timestamp"), 9, "frame");
    // pose_Rx and pose_Ry without pose_Rz (a fuzz finding: the reader read the missing column).
    std::string half_pose = "frame, timestamp, confidence, success, pose_Tx, pose_Ty, pose_Tz, pose_Rx, pose_Ry, x_0, y_0\n";
    half_pose += "1, 0, 0.9, 1, 0, 0, 500, 0.1, 0.2, 100, 200\n";
    // A frame number no integer holds (a fuzz finding: it was cast to long long).
    std::string huge_frame = line;
    huge_frame.replace(0, huge_frame.find(','), "1e58");
    std::string no_points;
    for (const char* name : {"frame", "timestamp", "confidence", "success"}) no_points += std::string(no_points.empty() ? "" : ", ") + name;

    const std::string fp_good = "fp,x,y\n3.5,31.5,0\n3.6,-31.5,0\n8.3,25,-64\n";
    std::string mediapipe = mediapipe_text(std::vector<Vec2>(points.begin(), points.begin() + 2), 640, 480);
    mediapipe.replace(mediapipe.find("  y:"), mediapipe.find('\n', mediapipe.find("  y:")) - mediapipe.find("  y:"), "  visibility: 2");
    std::vector<Vec2> mesh;
    while (mesh.size() < 470) mesh.insert(mesh.end(), points.begin(), points.end());
    mesh.resize(470);

    return std::vector<MalformedLandmarks>{
        {"short.pts", pts_text(fewer), "67 landmarks: no layout has that many (known: 68 (ibug68), 468 or 478", 71},
        {"declared.pts", "version: 1\nn_points: 68\n{\n1 2\n3 4\n}\n", "n_points (line 2) declares 68 points, the block holds 2", 6},
        {"nan.pts", nan_pts, "expected a number, found 'nan'", 5},
        {"unclosed.pts", unclosed, "the block opened at line 3 is not closed by '}'", 71},
        {"text.txt", "1 2\n3 abc\n", "expected a number, found 'abc'", 2},
        {"three.txt", ck.substr(0, ck.find('\n') + 1) + "1 2 3\n", "expected two numbers \"x y\", found 3 fields", 2},
        {"inf.txt", "1 2\ninf 2\n", "expected a number, found 'inf'", 2},
        {"truncated.csv", header + truncated, "comma-separated fields like the header, found", 2},
        {"no_y.csv", no_y + line, "column y_0 is missing beside x_0", 1},
        {"no_points.csv", no_points + "\n1, 0, 0.9, 1\n", "no landmark columns", 1},
        {"text_field.csv", header + text_field, "expected a number for x_3, found 'left'", 2},
        {"twice.csv", twice + line, "column 'frame' is given twice", 1},
        {"duplicate.csv", fp_good + "8.3,26,-64\n", "feature point 8.3 is given twice in one set (first at line 4)", 5},
        {"unknown.csv", fp_good + "12.1,0,0\n", "expected a feature point id", 5},
        {"empty.csv", "fp,x,y\n", "no feature point row after the header", 1},
        {"coincident.csv", "fp,x,y\n3.5,0,0\n3.6,0,0\n8.3,0,0\n", "all 3 points are at one place", 4},
        {"pupils.csv", "fp,x,y\n3.5,1,1\n3.6,1,1\n8.3,25,-64\n", "the pupils coincide", 4},
        {"no_pupil.csv", "fp,x,y\n3.5,31.5,0\n8.3,25,-64\n", "the set has no landmarks for pupil 3.6", 3},
        {"upside_down.csv", "fp,x,y\n3.5,31.5,0\n3.6,-31.5,0\n8.3,25,64\n2.1,0,110\n", "upside down", 5},
        {"shut.pts", pts_text(shut), "the pupils coincide (3.6 at the midpoint of landmarks 36 and 39", 72},
        {"no_y.pbtxt", mediapipe, "landmark 0 has no y", 3},
        {"comma.json", "{\"landmark\": [{\"x\": 0.1, \"y\": 0.2},]}", "malformed JSON: expected a value", 1},
        {"string.json", "[{\"x\": 0.1, \"y\": \"0.2\"}]", "expected a number for \"y\", found a string", 1},
        {"mesh.pbtxt", mediapipe_text(mesh, 640, 480), "470 landmarks: no layout has that many", 2352},
        {"half_pose.csv", half_pose, "the head pose's columns are incomplete", 1},
        {"huge_frame.csv", header + huge_frame, "frame '1e58' is out of range", 2},
        {"order.csv", "frame,fp,x,y\n3,3.5,1,0\n2,3.6,-1,0\n", "frame 2 after frame 3", 3},
    };
  }();
  return table;
}

}  // namespace fapkit::test
