#pragma once
// Encoders and decoders of the .nav sections that are not graphs: GRID, DIST, ALRT, the
// policies SAPL / OAPL and the text fields of BAKE (docs/asset-format.md). Decoders check
// every value before use and return false with the reader holding the error.

#include <string>
#include <vector>

#include "asset/byte_io.h"
#include "sgrl/nav_asset.h"

namespace sgrl::asset {

void writeGrid(ByteWriter& out, const Grid& grid);
bool readGrid(ByteReader& in, Grid& out);

void writeDistances(ByteWriter& out, const DistanceMap& map);
bool readDistances(ByteReader& in, const Grid& grid, DistanceMap& out);

/// The alert settings and the planning grid; the stored planning grid must equal the one
/// the distance map and settings give.
void writeAlert(ByteWriter& out, const AlertSettings& alert, const Grid& planning);
/// readAlert checks the planning cells against the alert areas of `alert.clearance`,
/// which the caller sets first (from ACLR, or the default centre rule without it).
bool readAlert(ByteReader& in, const DistanceMap& map, AlertSettings& alert, Grid& planning);
/// ACLR: the alert clearance rule, written only when it is not the paper's centre rule,
/// so that older runtimes still read default assets and refuse the others.
void writeClearanceRule(ByteWriter& out, ClearanceRule rule);
bool readClearanceRule(ByteReader& in, ClearanceRule& rule);

void writePolicy(ByteWriter& out, const NavPolicy& policy);
bool readPolicy(ByteReader& in, MdpKind expected, NavPolicy& out);

void writeTextFields(ByteWriter& out, const std::vector<NavTextField>& fields);
bool readTextFields(ByteReader& in, const char* field, std::vector<NavTextField>& out);

}  // namespace sgrl::asset
