// study/series_detail.h — what the study-file reader (study_file.cpp) and the step expansion
// (series.cpp) share: the site's zone and the instants of a list, each error naming the key.
#pragma once

#include "sciagraph/study/series.h"
#include "sciagraph/sun/time.h"

#include <string>

namespace sciagraph::study::detail {

/// The site's zone. \throws InputError(study.path, "site.timezone", "unknown time zone …").
sun::Zone site_zone(const Study& study);

/// The civil time of `text` (an instant of the list) in the site's zone.
/// \throws InputError(study.path, key, "\"text\": …") for a malformed time, a date that does not
/// exist or a local time in a spring-forward gap.
sun::CivilTime resolve_instant(const Study& study, const std::string& text, const std::string& key);

}  // namespace sciagraph::study::detail
