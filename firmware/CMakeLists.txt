# The controller's code. Generic parts (num/, model/) are header-only and shared with the host
# through cograsp_firmware_headers.
