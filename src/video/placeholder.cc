// Replaced by the video module.
namespace armbench {}
