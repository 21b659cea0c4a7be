// The tutorial's junction (examples/tutorial/3_junction.sinew) as a string: 30 N on a junction
// split between a central slip and two mirrored bands (T_band 9.97 N, T_CS 11.08 N).
#pragma once
#include <string>

inline const std::string kJunction = R"(param F = 30 N
param E_slip = 1 GPa
O = JOINT (-50, 0, 0) mm 1 mm /GROUNDED
A = JOINT (0, 0, 0) mm 1 mm
C = JOINT (30, 0, 0) mm 1 mm /GROUNDED
R = JOINT (30, 10, 0) mm 1 mm /GROUNDED
U = JOINT (30, -10, 0) mm 1 mm /GROUNDED
LR = TENDON A R (norm((30, 10, 0) mm)) 1 GPa 0.5 mm
LU = TENDON A U (norm((30, -10, 0) mm)) 1 GPa 0.5 mm
CS = TENDON A C 30 mm E_slip 0.5 mm
EC = MUSCLE A O 50 mm 1 GPa 0.5 mm law=force_source(F)
case pull { force EC F }
)";
