#pragma once
// The header of a PCD file (v0.7, as PCL writes it) and where x, y and z sit in its points:
// fields in any order, any of PCL's types (F 4/8, I and U 1/2/4/8), COUNT per field, DATA ascii,
// binary or binary_compressed.

#include "core/common/Status.h"

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace vgr {

struct PcdField {
    std::string name;
    int size = 4;            // bytes of one element
    char type = 'F';         // F float, I signed, U unsigned
    int count = 1;           // elements
    std::size_t offset = 0;  // of its first element in a binary point
};

struct PcdHeader {
    std::vector<PcdField> fields;
    int width = 0;
    int height = 0;
    long long points = -1;  // -1: not given (then width * height)
    std::string data;       // ascii, binary or binary_compressed
    std::size_t pointBytes = 0;
    int valuesPerPoint = 0;          // the sum of the counts: ascii tokens per point
    int xyz[3] = {-1, -1, -1};       // field index of x, y, z
    int xyzToken[3] = {-1, -1, -1};  // ascii token index of x, y, z within a point
};

// Reads the header up to and including its DATA line; `in` is left at the first data byte.
// Checks the header against itself: counts of SIZE, TYPE and COUNT equal to FIELDS, known
// types and sizes, x, y and z present, POINTS equal to WIDTH x HEIGHT.
Result<PcdHeader> readPcdHeader(std::istream& in, const std::string& path);

// One element of `field` at `p`, as a float.
float pcdValueAsFloat(const PcdField& field, const unsigned char* p);

}  // namespace vgr
