#pragma once
// Case files: one XML file per propeller (thesis Listing 3.1 under a root element), described in
// schemas/propeller.xsd and the README:
//   <Propeller name="...">
//     <PropGeometry bladeCount="4" hubRadius="0.316" tipRadius="1.625" radialCoordinate="ndr"
//                   geometrySpan="extend">
//       <ChordTable> ndr chord_m rows </ChordTable>
//       <TwistTable> ndr twist_deg rows </TwistTable>
//     </PropGeometry>
//     <AirfoilSet> <CoefTable ndr="0.0" fileName="a.polar"/> ... </AirfoilSet>
//   </Propeller>
// ndr = (r - R_hub)/(R_tip - R_hub); radialCoordinate="rOverR" makes the first column of both
// tables r/R instead. CoefTable positions are always ndr. Polar paths are relative to the case.
// Blade tables that stop short of the hub or the tip are extended linearly to them, with a
// warning (geometrySpan="extend", the default), or refused (geometrySpan="strict").
#include "../model/propeller.hpp"

#include <string>
#include <vector>

namespace propload {

struct CaseFile {
    std::string path;
    std::string xml; // the file's text, for provenance
    Propeller propeller;
    std::vector<std::string> warnings; // located, for the user: what the reader assumed
};

// Throws InputError naming the file, line and field. strict_geometry refuses blade tables that
// stop short of the hub or the tip whatever the file's geometrySpan says (--strict-geometry).
CaseFile read_case_file(const std::string& path, bool strict_geometry = false);

} // namespace propload
