#pragma once
/// \file drosophila.hpp
/// FLUSI's fruit fly (Drosophila melanogaster): the body BodyType=drosophila_maeda (Maeda's mesh
/// approximated as Aono et al.: a trunk on a curved centreline and an ellipsoidal head, FLUSI
/// body_geometry.f90 draw_body_drosophila_maeda; FLUSI draws no legs or antennae for it, whatever
/// HasDetails says) and the wing outlines WingShape=drosophila (Jan Gruber's outline) and
/// drosophila_maeda (Maeda & Liu), FLUSI wings_geometry.f90 Setup_Wing_Fourier_coefficients.

#include "insect/fourier_wing.hpp"
#include "insect/shapes.hpp"

namespace wingbeat::insect {

/// χ of the drosophila_maeda body at a point of the body frame: FLUSI's max of its two parts,
/// the trunk (a tube about an arc in the x-z plane, its section in each meridian plane a disc
/// of radius R0(s)) and the head (an ellipsoid of semi-axes 0.0925, 0.135, 0.135 at (0.17, 0, −0.1)).
double drosophila_maeda_body(const Vec3& x_body, double h, double safety);
double drosophila_maeda_trunk(const Vec3& x_body, double h, double safety);
double drosophila_maeda_head(const Vec3& x_body, double h, double safety);

BodyShapePtr make_drosophila_maeda_body();
const FourierWing& drosophila_wing();
const FourierWing& drosophila_maeda_wing();
WingShapePtr make_drosophila_wing();
WingShapePtr make_drosophila_maeda_wing();

}  // namespace wingbeat::insect
