# One ordered pair (receiver, sender) of the thesis's tables 3-2/3-3: what the receiving node
# did with the sender's contributions. Every received contribution ends in exactly one of
# validated / rejected / obsolete / overflow (or is still queued).
string sender
uint32 sender_slots      # highest slot seen from the sender + 1
uint32 received
uint32 not_received      # sender_slots - received: lost, or rejected by the sender itself
uint32 validated         # passed external validation and assimilated
uint32 rejected          # failed external validation, or malformed
uint32 obsolete          # older than the receiver's last update - epsilon
uint32 overflow          # dropped: the receiver's queue was full
uint32 untestable        # Rao's S singular (also counted in validated or rejected)
uint32 wrong_layout      # another state layout or dimension (not passed to the filter)
uint32 future            # stamped later than the receiver's clock + tolerance (not passed)
uint32 duplicate         # the same slot and stamp received again (not passed)
