// SPDX-License-Identifier: MIT
#include "runner/reusable_data.h"

#include "core/error.h"

namespace armbench {

mjData* ReusableData::Reset(const std::shared_ptr<const mjModel>& model) {
  if (data_ && model_ == model) {
    mj_resetData(model.get(), data_.get());
  } else {
    data_.reset(mj_makeData(model.get()));
    ARMBENCH_DEMAND(data_);
    model_ = model;
  }
  return data_.get();
}

}  // namespace armbench
