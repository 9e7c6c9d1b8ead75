// SPDX-License-Identifier: MIT
#include "video/tile_layout.h"

#include <algorithm>

namespace armbench::video {
namespace {

// A panel of text_height px under the scene (and the strip): the tile's rectangles, or
// placement kNone when the scene would keep less than its share.
TileLayout Under(mjrRect tile, int text_height, int strip_min, int strip_max,
                 PanelPlacement placement) {
  TileLayout l;
  int strip = 0;
  if (strip_max > 0)
    strip = std::clamp(tile.height - tile.height / 3 - text_height, strip_min, strip_max);
  const int scene = tile.height - text_height - strip;
  const int min_scene = strip_max > 0 ? tile.height / 4 : tile.height / 3;
  if (scene < std::max(1, min_scene)) return l;
  l.placement = placement;
  const int top = tile.bottom + tile.height;
  l.scene = mjrRect{tile.left, top - scene, tile.width, scene};
  l.strip = mjrRect{tile.left, top - scene - strip, tile.width, strip};
  l.panel = mjrRect{tile.left, tile.bottom, tile.width, text_height};
  return l;
}

int SquareSide(const mjrRect& r) { return std::min(r.width, r.height); }

}  // namespace

TileLayout LayOutTile(mjrRect tile, TextBox caption, TextBox table, int strip_min, int strip_max,
                      std::optional<PanelPlacement> only) {
  const bool has_table = table.width > 0 && table.height > 0;
  const int wide = std::max(caption.width, table.width);
  TileLayout best;
  const auto consider = [&](const TileLayout& l) {
    if (l.placement == PanelPlacement::kNone) return;
    if (only && l.placement != *only && l.placement != PanelPlacement::kCaptionOnly) return;
    if (best.placement == PanelPlacement::kNone || SquareSide(l.scene) > SquareSide(best.scene))
      best = l;
  };
  if (!has_table) {
    if (caption.width <= tile.width)
      consider(Under(tile, caption.height, strip_min, strip_max, PanelPlacement::kUnderBeside));
  } else {
    if (caption.width + table.width <= tile.width)
      consider(Under(tile, std::max(caption.height, table.height), strip_min, strip_max,
                     PanelPlacement::kUnderBeside));
    if (wide <= tile.width)
      consider(Under(tile, caption.height + table.height, strip_min, strip_max,
                     PanelPlacement::kUnderStacked));
    if (strip_max == 0 && 2 * wide <= tile.width && caption.height + table.height <= tile.height) {
      TileLayout side;
      side.placement = PanelPlacement::kSide;
      side.scene = mjrRect{tile.left, tile.bottom, tile.width - wide, tile.height};
      side.strip = mjrRect{tile.left, tile.bottom, tile.width - wide, 0};
      side.panel = mjrRect{tile.left + tile.width - wide, tile.bottom, wide, tile.height};
      consider(side);
    }
    if (best.placement == PanelPlacement::kNone && caption.width <= tile.width)
      consider(Under(tile, caption.height, strip_min, strip_max, PanelPlacement::kCaptionOnly));
  }
  if (best.placement == PanelPlacement::kNone) {  // no text: the scene (and strip) take the tile
    best = Under(tile, 0, strip_min, strip_max, PanelPlacement::kNone);
    best.placement = PanelPlacement::kNone;
    if (best.scene.height == 0) best.scene = tile;
    return best;
  }
  // The caption at the panel's top left; the table at its top right or under the caption.
  const mjrRect& p = best.panel;
  const int top = p.bottom + p.height;
  best.caption = mjrRect{p.left, top - caption.height, caption.width, caption.height};
  switch (best.placement) {
    case PanelPlacement::kUnderBeside:
      if (has_table)
        best.table =
            mjrRect{p.left + p.width - table.width, top - table.height, table.width, table.height};
      break;
    case PanelPlacement::kUnderStacked:
    case PanelPlacement::kSide:
      best.table = mjrRect{p.left, top - caption.height - table.height, table.width, table.height};
      break;
    default:
      break;
  }
  return best;
}

}  // namespace armbench::video
