#pragma once
// A figure for gnuplot: named series of (x, y) points on one set of axes, written as a data
// file and a gnuplot script in a temporary directory and rendered by running `gnuplot` (the
// program named by $TITAN_GNUPLOT, else gnuplot on the PATH) into PNG and SVG files.

#include <string>
#include <vector>

namespace titan::client {

//! One curve or point set of a figure, in the units of the figure's axes.
struct PlotSeries {
  std::string title;            //!< legend entry
  std::vector<double> x;        //!< abscissae [the x axis' unit]
  std::vector<double> y;        //!< ordinates [the y axis' unit], as many as x
  std::string style = "lines";  //!< gnuplot style: "lines", "points" or "linespoints"
  std::string axes = "x1y1";    //!< "x1y1", "x1y2" (right axis) or "x2y1" (top axis)
  int dash = 1;                 //!< gnuplot dash type (1 solid, 2 dashed, 3 dotted, ...)
  double width = 1.5;           //!< line width [gnuplot units]
  std::string color;            //!< "#rrggbb", or empty for gnuplot's sequence
};

//! A figure: title, axis labels with their units, and its series.
struct PlotSpec {
  std::string title;
  std::string x_label;            //!< with the unit, e.g. "time, s"
  std::string y_label;            //!< with the unit
  std::string y2_label;           //!< right axis (series with axes "x1y2"); empty: none
  std::string x2_label;           //!< top axis (series with axes "x2y1"); empty: none
  bool log_y2 = false;            //!< logarithmic right axis
  std::string note;               //!< text under the title (lines separated by '\n'); empty: none
  std::string key = "top right";  //!< gnuplot key position, e.g. "bottom right"
  double x_tic_step = 0.0;        //!< [x unit] distance of the x tics; 0: gnuplot's choice
  std::vector<PlotSeries> series;
};

//! Which files RenderPlot writes.
struct PlotFormats {
  bool png = true;
  bool svg = true;
};

//! "png", "svg" or "png,svg" (either order) into formats; throws std::invalid_argument naming
//! the option and the value otherwise.
PlotFormats ParsePlotFormats(const std::string& text);

//! Renders spec into stem.png and/or stem.svg and returns the paths written. The data file and
//! script go to a temporary directory that is removed afterwards, unless keep_script: then
//! they are written beside the figure as stem.dat and stem.gp. Throws std::invalid_argument
//! for a figure without series or a series whose x and y differ in length or that has no
//! points, and std::runtime_error naming gnuplot when it is missing or fails (with its
//! messages).
std::vector<std::string> RenderPlot(const PlotSpec& spec, const std::string& stem,
                                    const PlotFormats& formats, bool keep_script = false);

}  // namespace titan::client
