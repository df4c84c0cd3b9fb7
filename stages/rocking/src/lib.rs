//! placeholder, replaced by the rocking helper
