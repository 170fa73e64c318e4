// Internal: how an output folder is replaced in one step, and how poecal recognises its
// own folders. A run stages the complete new folder beside --out, then swaps
// it with the old one by one rename(2): a run killed at any moment leaves the
// old folder or the new one, and what it leaves beside them (named
// .NAME.poecal-*-PID) is removed by the next run on the same --out.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace poecal::detail {

/// `.NAME.TAG-PID` beside `target`: the names of staging and backup folders.
std::filesystem::path sibling_path(const std::filesystem::path& target, std::string_view tag);

/// Removes what killed runs left beside `target` (staging and backup folders of
/// processes that are gone); a backup whose target is missing is put back.
void clean_leftovers(const std::filesystem::path& target);

/// InputError unless `target` is missing, empty, or has poecal's manifest, or `force`.
void check_writable_folder(const std::filesystem::path& target, bool force);

/// The file list of a manifest (empty when `folder` has none).
std::vector<std::string> read_manifest(const std::filesystem::path& folder);

/// The manifest text for the files a run wrote (sorted, one per line).
std::string manifest_text(std::vector<std::string> files);

/// Links into `staging` the files of `target` that are not poecal's: neither
/// written now (`written`) nor listed in its manifest. InputError when one
/// collides with a written file or folder.
void carry_over_other_files(const std::filesystem::path& target, const std::filesystem::path& staging,
                            const std::vector<std::string>& written);

/// Puts `staging` in place of `target` in one step (renameat2 RENAME_EXCHANGE),
/// then removes the old folder. Without exchange support: two renames, and
/// clean_leftovers repairs a kill between them.
void swap_into_place(const std::filesystem::path& staging, const std::filesystem::path& target);

}  // namespace poecal::detail
