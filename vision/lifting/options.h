// LiftingOptions: every tuned number of the colour lifting (vision/ground_lifting.h),
// each with the reason for its default. Colour differences are sums over the
// three channels (0..765); lengths are image pixels, rows and columns of
// images about 320x240 (wider ones are subsampled first); misses are a fit's
// rows and columns. The stages that use them: vision/lifting/README.md.
#pragma once

#include <cstddef>

namespace els {

struct LiftingOptions {
  // Ground (vision/lifting/ground.cc).
  int ground_colour_tolerance = 6;  // a seed is this near its row's median colour: the ground's, in a row mostly ground
  int ground_step = 9;              // the ground grows into neighbours this alike: soft shadows and fall-off stay ground
  int along_edge = 16;              // times 1 + the image's noise, across a step up: a face's edge, not ground
  int min_colour_brightness = 30;   // darker pixels have no colour to tell

  // Regions (vision/lifting/regions.cc).
  int join_tolerance = 36;          // neighbours this alike are one region: one face's shading
  double chroma_tolerance = 0.05;   // or of this alike r, g shares of r + g + b: one object's faces differ in brightness
  int min_region = 40;              // pixels; smaller regions are highlights and join the neighbour they border most
  int min_tint_brightness = 60;     // pixels this bright or more count in a region's mean tint
  double min_hue = 0.06;            // a region this tinted took in the shadows its fringe trims
  double fringe_hue = 0.3;          // a pixel with less of its region's tint than this share is fringe
  double max_fringe = 0.15;         // of a region's pixels its fringe may be, unless that is a shadow
  double max_lit = 0.02;            // of the fringe as bright as the ground, at most, for a shadow of any share

  // Shape fit (vision/lifting/shape_fit.cc).
  double width_weight = 0.5;        // of a pixel of width misfit, against one of the top or bottom row
  double shift_weight = 0.5;        // of a pixel a silhouette's middle sits off the region's, likewise
  int cube_yaws = 12;               // a cube's turns from the line of sight tried over a quarter turn: 7.5 degrees apart
  double hidden_excess = 0.25;      // of a pixel a silhouette wider than a region hidden at its side costs
  double hidden_side = 0.2;         // of a region's rows ending at another region: that side may be hidden
  double bowl_cost = 0.75;          // added to a bowl's miss: from above its outline is nearly a sphere's
  double tie_margin = 1;            // misses this close between a cube and a cylinder: shading decides
  double max_shading_sight = 30;    // degrees below the horizon, at most, for shading to decide (higher, tops tell)
  double curved_share = 0.12;       // of a side's brightness variance two flat faces leave: a cylinder's
  double min_shading = 5;           // brightness spread across a side below which shading tells nothing
  double shading_top = 0.4, shading_bottom = 0.9;  // of a region's height, the band whose shading is read
  int foot_columns = 3;             // columns a foot is tried below when one side may be hidden
  int outline_columns = 8;          // of the middle half, about, whose outline places the top and foot
  size_t max_regions = 32;          // regions fitted, cuts made and joins tried, at most: an image of more is no CLEVR scene

  // Cuts and joins (vision/lifting/cuts.cc, joins.cc).
  double split_gain = 2;            // misses a cut or a join must save: less is a fit's noise
  int min_border = 4;               // edges two regions share, at least, to be joined
  double min_tint = 0.03;           // a region's mean tint this far from gray has a hue
  double max_hue_turn = 0.5;        // radians between two regions' hues, at most, to be joined
  int min_jump = 4;                 // pixels an outline jumps by where it is cut
  int min_part = 4;                 // rows or columns a cut leaves on either side
  size_t max_cuts = 4;              // the largest jumps tried
  int edge_step = 30;               // colour step across a line that marks an edge there
  double edge_share = 0.6;          // of a line's pixels that step so, at least, to be cut there
  size_t max_edge_cuts = 2;         // the longest such lines tried
  double ground_cost = 3;           // region pixels a cover must gain for each ground pixel it takes
  double peel_share = 0.5;          // of the whole's miss the part a silhouette covers may miss, at most
  int cover_margin = 2;             // pixels around a cover that are its rim
  int cover_slack = 3;              // pixels a cover may reach past its region's top, left and right
  int cover_grid = 16;              // a cover's feet are first tried on a grid this many steps high

  // Camouflage (vision/lifting/camouflage.cc): a gray object on the gray ground.
  double min_camouflage = 0.05;     // of a camouflaged shape's silhouette its region is, at least
  double max_camouflage = 0.8;      // and at most (else little of it is hidden)
  double min_lit_share = 0.5;       // of its region brighter than the ground, at least: a shadow has none
  double camouflage_edge = 12;      // mean colour step across the outline of the ground it takes, at least
  double top_share = 0.75;          // of a top face and of the region, at least, both hold: the region is the top
  int edge_reach = 3;               // pixels either way of that outline where its step is looked for

  // Solids (vision/lifting/surface.cc).
  double score_miss = 10;           // a fit's miss that halves its solid's score
  double score_pixels = 100;        // region pixels that halve it likewise: small regions are often not objects

  int max_width = 480;              // pixels; a wider image is subsampled by a whole factor first (FuseFromGround)
};

}  // namespace els
