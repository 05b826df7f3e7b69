# Nothing but comments: an empty document.
