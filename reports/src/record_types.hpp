// Internal: the record types the report pages draw from, by their short names.
#pragma once

#include "poecal/record/compare_record.hpp"
#include "poecal/record/result_record.hpp"

namespace poecal::reports {

using record::BadPose;
using record::ColorKey;
using record::ColumnScaled;
using record::ComplianceInfo;
using record::ErrorSummary;
using record::FloorInfo;
using record::Identifiability;
using record::IterationRecord;
using record::JointAxisPair;
using record::Noise;
using record::ParameterCorrelation;
using record::Parameters;
using record::PoseErrors;
using record::Reference;
using record::RegistrationInfo;
using record::RenderRecord;
using record::ResultRecord;
using record::RobustInfo;
using record::SetResult;
using record::SetStatistics;
using record::UnidentifiableCombination;

}  // namespace poecal::reports
