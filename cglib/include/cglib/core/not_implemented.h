/// \file
/// `cglib::NotImplemented`: what a function of the students' skeleton throws until its task
/// is done, so that every program and test says which task is missing ("task 1a:
/// Image::create_gaussian_kernel_1d is not implemented yet") instead of failing later in a
/// way that hides it.
#pragma once

#include <stdexcept>
#include <string>

namespace cglib {

/// A task of the exercise sheet that is not done yet.
class NotImplemented : public std::logic_error
{
public:
    /// `task` as the sheet numbers it ("1a", "2b", "3"), `function` as the sheet names it.
    NotImplemented(const std::string& task, const std::string& function)
        : std::logic_error("task " + task + ": " + function + " is not implemented yet")
        , m_task(task)
    {
    }
    /// The task, e.g. "1a".
    const std::string& task() const { return m_task; }

private:
    std::string m_task;
};

} // namespace cglib
