// Core results -> proto messages: api/result_conversion.h's functions, named in the server's
// namespace so the service and its tests speak of one set of names.
#pragma once

#include "api/result_conversion.h"

namespace zermelo::server {

using api::SetSpan;
using api::SetTime;
using api::ToDuration;
using api::ToProtoCycle;
using api::ToProtoDeparture;
using api::ToProtoOutcome;
using api::ToProtoPlan;
using api::ToProtoProgress;
using api::ToProtoResult;
using api::ToProtoSample;
using api::ToProtoTermination;
using api::ToStage;

}  // namespace zermelo::server
